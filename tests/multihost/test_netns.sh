#!/usr/bin/env bash
# The docker/compose.yaml topology without a Docker engine: world, convoy and scouts on three hosts
# (network namespaces this test creates) joined by a bridge, UDP only (no shared memory across
# hosts). The mission's report must equal the one-process run, and a scout killed on its host is
# dropped by the world across the network.
source "$(dirname "$0")/../integration/lib.sh"
if [[ $(id -u) -ne 0 ]] || ! command -v ip >/dev/null; then
  echo "SKIP: needs root and iproute2 to create network namespaces"
  exit 77
fi
tag=e$$
hosts=(world convoy scouts)
namespaces=()
extra_cleanup() {
  for h in "${hosts[@]}"; do ip netns del "$tag-$h" 2>/dev/null || true; done
  ip netns del "$tag-sw" 2>/dev/null || true
  for ns in "${namespaces[@]:-}"; do [[ -n $ns ]] && ip netns del "$ns" 2>/dev/null || true; done
}
# The switch is a bridge in a namespace of its own, so that the host's netfilter never sees its
# frames (a Docker daemon sets the host's FORWARD policy to DROP). Where br_netfilter is loaded,
# bridged frames still go through the iptables of the bridge's namespace: bridge-nf-call-* are per
# namespace since Linux 5.3 and 1 in a new one; off in this one (earlier kernels: host-wide, left alone).
ip netns add "$tag-sw"
if [[ -e /proc/sys/net/bridge/bridge-nf-call-iptables ]] \
  && printf '%s\n' 5.3 "$(uname -r | cut -d- -f1)" | sort -CV; then
  ip netns exec "$tag-sw" sysctl -qw net.bridge.bridge-nf-call-iptables=0 \
    net.bridge.bridge-nf-call-ip6tables=0 net.bridge.bridge-nf-call-arptables=0 \
    || echo "note: bridge-nf-call-* stay on in the switch namespace"
fi
ip -n "$tag-sw" link add br0 type bridge
ip -n "$tag-sw" link set br0 up
n=1
for h in "${hosts[@]}"; do
  ns="$tag-$h"
  ip netns add "$ns"
  ip link add "$tag$n" type veth peer name "${tag}p$n"
  ip link set "$tag$n" netns "$ns"
  ip link set "${tag}p$n" netns "$tag-sw"
  ip -n "$tag-sw" link set "${tag}p$n" master br0 up
  ip -n "$ns" addr add "10.213.77.$n/24" dev "$tag$n"
  ip -n "$ns" link set "$tag$n" up
  ip -n "$ns" link set lo up
  ip -n "$ns" route add 224.0.0.0/4 dev "$tag$n"
  n=$((n + 1))
done
export ESCORT_TRANSPORT=udp
# For `start NAME on HOST CMD...` only: exec, so that the PID start records is the program's.
on() { local h=$1; shift; exec ip netns exec "$tag-$h" "$@"; }

# Only the world gets the mission's options: the robots adopt its escort/mission.
MISSION=(--seed 3 --scouts 3 --set weights.distance_transform=2)
"$BIN/escort-sim" -q "${MISSION[@]}" --report "$WORK/sim.json" >/dev/null
three_hosts() {  # three_hosts PREFIX REPORT: MISSION by hand on the world's, convoy's and scouts' hosts
  local p=$1 report=$2 rc=0
  start "${p}world" on world "$BIN/escort-world" "${MISSION[@]}" --report "$report" --wait 60
  local world=${PIDS[-1]}
  start "${p}convoy" on convoy "$BIN/escort-convoy" --wait 60
  for id in 1 2 3; do
    start "${p}scout$id" on scouts "$BIN/escort-scout" --id "$id" --wait 60
  done
  wait_pid "$world" 300 || rc=$?
  ((rc == 0)) || fail "escort-world (${p:-plain}) exited $rc"
  diff "$WORK/sim.json" "$report" || fail "the report across hosts (${p:-plain}) differs from the one-process run"
}
three_hosts "" "$WORK/net.json"
echo "three hosts: identical report"

# A scout dies on its host: the world, on another host, drops it and the mission goes on.
export ESCORT_DOMAIN=$((ESCORT_DOMAIN + 1))
start world2 on world "$BIN/escort-world" --seed 4 --scouts 2 --rate 60 --report "$WORK/net2.json" --wait 60
world2=${PIDS[-1]}
start convoy2 on convoy "$BIN/escort-convoy" --wait 60
start scout21 on scouts "$BIN/escort-scout" --id 1 --wait 60
start scout22 on scouts "$BIN/escort-scout" --id 2 --wait 60
victim=${PIDS[-1]}
wait_log "$WORK/scout22.log" "in the roster" 60 || fail "scout 2 never joined"
sleep 2
kill -KILL "$victim"
wait_log "$WORK/world2.log" "escort-scout-2 lost" 15 || fail "the world did not notice the death across hosts"
rc=0; wait_pid "$world2" 300 || rc=$?
((rc == 0)) || fail "escort-world (second mission) exited $rc"
grep -q '"outcome": "goal_reached"' "$WORK/net2.json" || fail "second mission: $(head -3 "$WORK/net2.json")"
echo "scout killed on its host: dropped, goal reached"

# The first mission again with DDS Security on (issue 17): every host its identities, same report.
"$BIN/escort-pki" init "$WORK/keys" --scouts 3 >/dev/null || fail "escort-pki"
export ESCORT_DOMAIN=$((ESCORT_DOMAIN + 1)) ESCORT_SECURITY=$WORK/keys
three_hosts secure- "$WORK/secure.json"
echo "three hosts with DDS Security: identical report"
unset ESCORT_SECURITY


for tool in python3 jq; do  # scripts/debian-packages.txt has both
  command -v "$tool" >/dev/null || { echo "SKIP: the network faults need $tool"; exit 77; }
done
# ---- Network faults. Hosts $tag-NET-{world,convoy,sa,sb} on 10.213.NET.0/24, joined by linkemu.
hub_hosts() {  # hub_hosts NET LINKEMU-OPTION...: the four hosts and their links (the hub runs until cleanup)
  local net=$1 n=1 h; shift
  local taps=()
  for h in world convoy sa sb; do taps+=("${tag}n${net}t$n"); n=$((n + 1)); done
  start "hub$net" /usr/bin/env python3 "$(dirname "$0")/linkemu.py" --stats "$WORK/hub$net.stats" "$@" "${taps[@]}"
  wait_log "$WORK/hub$net.log" ready 20 || fail "linkemu did not start"
  n=1
  for h in world convoy sa sb; do
    local ns="$tag-$net-$h" dev="${taps[$((n - 1))]}"
    ip netns add "$ns"
    namespaces+=("$ns")
    ip link set "$dev" netns "$ns"
    ip -n "$ns" addr add "10.213.$net.$n/24" dev "$dev"
    ip -n "$ns" link set "$dev" up
    ip -n "$ns" link set lo up
    [[ " $* " == *" --no-multicast "* ]] || ip -n "$ns" route add 224.0.0.0/4 dev "$dev"
    n=$((n + 1))
  done
}
small=(--set map.width=120 --set map.height=200 --set intruders.count=6)
team=(--set mission.seed=5 --set mission.scouts=4 "${small[@]}")
"$BIN/escort-sim" -q --seed 5 --scouts 4 "${small[@]}" --report "$WORK/small.json" >/dev/null
fault_mission() {  # fault_mission NET NAME: world, convoy, scouts 1-2 on sa and 3-4 on sb; report $WORK/NAME.json
  local net=$1 name=$2 id
  start "$name-world" ip netns exec "$tag-$net-world" "$BIN/escort-world" "${team[@]}" --report "$WORK/$name.json" --wait 60
  start "$name-convoy" ip netns exec "$tag-$net-convoy" "$BIN/escort-convoy" "${team[@]}" --wait 60
  for id in 1 2 3 4; do
    local h=sa; ((id > 2)) && h=sb
    start "$name-scout$id" ip netns exec "$tag-$net-$h" "$BIN/escort-scout" --id "$id" "${team[@]}" --wait 60
  done
}
check_report() {  # check_report FILE: goal reached, nothing lost or rejected (fields another branch adds: when present)
  jq -e '.outcome == "goal_reached"' "$1" >/dev/null || fail "$1: outcome $(jq -c .outcome "$1")"
  jq -e '(.patches_lost // 0) == 0 and (.sightings_lost // 0) == 0' "$1" >/dev/null ||
    fail "$1: data lost: $(jq -c '{patches_sent, patches_received, patches_lost, sightings_lost}' "$1")"
  jq -e '(.rejected // {}) == {}' "$1" >/dev/null || fail "$1: samples rejected: $(jq -c .rejected "$1")"
}

export ESCORT_DOMAIN=$((ESCORT_DOMAIN + 1))  # the namespaces are new networks; a domain of its own all the same
t0=$SECONDS
hub_hosts 78 --delay 20 --loss 5 --seed 5
first=${#PIDS[@]}
fault_mission 78 lossy
rc=0; wait_pid "${PIDS[$first]}" 300 || rc=$?
((rc == 0)) || fail "escort-world over delayed, lossy links exited $rc"
check_report "$WORK/lossy.json"
[[ $(jq -r .trajectory_digest "$WORK/lossy.json") == $(jq -r .trajectory_digest "$WORK/small.json") ]] ||
  fail "over delayed, lossy links the trajectory differs from the one-process run"
echo "links with 20 ms delay and 5 % loss: goal reached, nothing lost, same trajectory ($((SECONDS - t0)) s; hub: $(cat "$WORK/hub78.stats" 2>/dev/null))"
[[ ${ESCORT_NETNS_FULL:-0} == 1 ]] || { echo "ok"; exit 0; }

cut_mission() {  # cut_mission NET NAME: fault_mission, then host sb's link goes down mid-mission
  local net=$1 name=$2 first=${#PIDS[@]}
  fault_mission "$net" "$name"
  local world=${PIDS[$first]} s3=${PIDS[$((first + 4))]} s4=${PIDS[$((first + 5))]}
  wait_log "$WORK/$name-scout4.log" "in the roster" 90 || fail "$name: scout 4 never joined"
  wait_log "$WORK/$name-scout3.log" "in the roster" 30 || fail "$name: scout 3 never joined"
  sleep 3
  ip -n "$tag-$net-sb" link set "${tag}n${net}t4" down
  local cut=$SECONDS
  wait_log "$WORK/$name-world.log" "escort-scout-3 lost" 20 || fail "$name: the world did not drop scout 3 of the cut host"
  wait_log "$WORK/$name-world.log" "escort-scout-4 lost" 20 || fail "$name: the world did not drop scout 4 of the cut host"
  echo "$name: scouts of the cut host dropped $((SECONDS - cut)) s after the cut"
  local rc=0; wait_pid "$world" 300 || rc=$?
  ((rc == 0)) || fail "$name: escort-world exited $rc"
  check_report "$WORK/$name.json"
  jq -e '(.robots_lost // [3, 4] | map(if type == "object" then .id else . end) | sort) == [3, 4]' "$WORK/$name.json" >/dev/null ||
    fail "$name: robots_lost is not scouts 3 and 4: $(jq -c .robots_lost "$WORK/$name.json")"
  for pid in "$s3" "$s4"; do  # cut off from the world, they end on the clock timeout
    rc=0; wait_pid "$pid" 30 || rc=$?
    ((rc != 124)) || fail "$name: a scout of the cut host is still running"
  done
}

export ESCORT_DOMAIN=$((ESCORT_DOMAIN + 1))
t0=$SECONDS
cut_mission 78 cut
echo "one host cut off mid-mission: its scouts lost, goal reached ($((SECONDS - t0)) s)"

# The same with a discovery server on the world's host and no multicast at all (the hub drops it).
export ESCORT_DOMAIN=$((ESCORT_DOMAIN + 1))
t0=$SECONDS
hub_hosts 79 --delay 20 --loss 5 --seed 6 --no-multicast
export ROS_DISCOVERY_SERVER="10.213.79.1:11811"
start ds ip netns exec "$tag-79-world" fast-discovery-server -i 0 -l 10.213.79.1 -p 11811
cut_mission 79 dscut
echo "discovery server, multicast off, one host cut off: its scouts lost, goal reached ($((SECONDS - t0)) s; hub: $(cat "$WORK/hub79.stats" 2>/dev/null))"
echo "ok"
