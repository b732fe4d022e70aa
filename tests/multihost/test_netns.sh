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
extra_cleanup() {
  for h in "${hosts[@]}"; do ip netns del "$tag-$h" 2>/dev/null || true; done
  ip netns del "$tag-sw" 2>/dev/null || true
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
on() { local h=$1; shift; ip netns exec "$tag-$h" "$@"; }

"$BIN/escort-sim" -q --seed 3 --scouts 3 --report "$WORK/sim.json" >/dev/null
start world ip netns exec "$tag-world" "$BIN/escort-world" --seed 3 --scouts 3 --report "$WORK/net.json" --wait 60
world=${PIDS[-1]}
start convoy ip netns exec "$tag-convoy" "$BIN/escort-convoy" --set mission.seed=3 --wait 60
for id in 1 2 3; do
  start "scout$id" ip netns exec "$tag-scouts" "$BIN/escort-scout" --id "$id" --set mission.scouts=3 --set mission.seed=3 --wait 60
done
rc=0; wait_pid "$world" 300 || rc=$?
((rc == 0)) || fail "escort-world exited $rc"
diff "$WORK/sim.json" "$WORK/net.json" || fail "the report across hosts differs from the one-process run"
echo "three hosts: identical report"

# A scout dies on its host: the world, on another host, drops it and the mission goes on.
export ESCORT_DOMAIN=$((ESCORT_DOMAIN + 1))
start world2 ip netns exec "$tag-world" "$BIN/escort-world" --seed 4 --scouts 2 --rate 60 --report "$WORK/net2.json" --wait 60
world2=${PIDS[-1]}
start convoy2 ip netns exec "$tag-convoy" "$BIN/escort-convoy" --set mission.seed=4 --wait 60
start scout21 ip netns exec "$tag-scouts" "$BIN/escort-scout" --id 1 --set mission.scouts=2 --wait 60
start scout22 ip netns exec "$tag-scouts" "$BIN/escort-scout" --id 2 --set mission.scouts=2 --wait 60
victim=${PIDS[-1]}
wait_log "$WORK/scout22.log" "in the roster" 60 || fail "scout 2 never joined"
sleep 2
kill -KILL "$victim"
wait_log "$WORK/world2.log" "escort-scout-2 lost" 15 || fail "the world did not notice the death across hosts"
rc=0; wait_pid "$world2" 300 || rc=$?
((rc == 0)) || fail "escort-world (second mission) exited $rc"
grep -q '"outcome": "goal_reached"' "$WORK/net2.json" || fail "second mission: $(head -3 "$WORK/net2.json")"

# The first mission again with DDS Security on (issue 17): every host its identities, same report.
"$BIN/escort-pki" init "$WORK/keys" --scouts 3 >/dev/null || fail "escort-pki"
export ESCORT_DOMAIN=$((ESCORT_DOMAIN + 1)) ESCORT_SECURITY=$WORK/keys
start sworld ip netns exec "$tag-world" "$BIN/escort-world" --seed 3 --scouts 3 --report "$WORK/secure.json" --wait 60
sworld=${PIDS[-1]}
start sconvoy ip netns exec "$tag-convoy" "$BIN/escort-convoy" --set mission.seed=3 --wait 60
for id in 1 2 3; do
  start "sscout$id" ip netns exec "$tag-scouts" "$BIN/escort-scout" --id "$id" --set mission.scouts=3 --set mission.seed=3 --wait 60
done
rc=0; wait_pid "$sworld" 300 || rc=$?
((rc == 0)) || fail "the secure escort-world exited $rc"
diff "$WORK/sim.json" "$WORK/secure.json" || fail "the secure report across hosts differs from the one-process run"
echo "three hosts with DDS Security: identical report"
echo "ok"
