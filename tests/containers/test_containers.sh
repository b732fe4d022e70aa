#!/usr/bin/env bash
# The container images and docker/compose.yaml, for real (`make test-containers`; not part of ctest):
#  1. a Docker engine: the one DOCKER_HOST or /var/run/docker.sock answers on, else (as root) a
#     private dockerd this test starts, Debian's docker.io installed with apt-get when missing;
#  2. the debian:12 base image: present, pulled, or (where only the Debian mirror is reachable)
#     made with debootstrap from this machine's own apt sources and `docker import`ed;
#  3. docker/Dockerfile built once (its size and build time printed);
#  4. the lockstep compose mission: its report must be byte-identical to escort-sim's (in the image);
#  5. the watchable mission (profile live): scout 2 SIGKILLed mid-mission, the world must log it
#     lost and the mission still reach the goal.
# Everything it created goes on exit: containers, network, images (on a daemon that was already
# running), the daemon and its state (its own), and what a daemon changes in the host's network
# stack (ip_forward, bridge-nf-call-*, iptables) is put back. Its own daemon runs with --iptables=false,
# --ip-forward=false and --bridge=none: it leaves the host's FORWARD policy and NAT tables alone
# (a daemon that manages them sets FORWARD to DROP, which cuts Linux bridges in this namespace).
# Exit 77 (skip) where no Docker engine can run, with the reason.
# Environment: ESCORT_CONTAINERS_CACHE=DIR keeps its own daemon's images (and the debootstrap
# tarball) in DIR between runs, so that a second run rebuilds only what changed.
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
tag=escort-ct$$
WORK=$(mktemp -d "${TMPDIR:-/tmp}/escort-containers.XXXXXX")
chmod 755 "$WORK"
project=$tag
cache=${ESCORT_CONTAINERS_CACHE:-}
image=$tag-image
[[ -n $cache ]] && image=escort-test  # kept in the cache, under one name
own_daemon=0 dockerd_pid="" imported_base=0 tagged=() fw_rule=0
declare -A sysctl_before=()

say() { echo "== $*"; }
fail() { echo "FAIL: $*" >&2; exit 1; }
skip() { echo "SKIP: $*"; exit 77; }

DOCKER=$(command -v /usr/bin/docker || command -v docker || true)
compose() {
  if [[ -n ${COMPOSE_V2:-} ]]; then "$DOCKER" compose "$@"; else docker-compose "$@"; fi
}
pc() { compose -p "$project" -f "$root/docker/compose.yaml" "$@"; }
engine_answers() { [[ -n $DOCKER ]] && timeout 20 "$DOCKER" info >/dev/null 2>&1; }

iptables_rules() { iptables-save | grep -v '^#' | sed 's/ \[[0-9]*:[0-9]*\]$//'; }

cleanup() {
  local rc=$?
  set +e
  if ((rc != 0 && rc != 77)); then
    for f in "$WORK"/*.log; do [[ -f $f ]] && { echo "---- $f"; tail -n 40 "$f"; }; done
  fi
  if [[ -n $DOCKER ]] && engine_answers; then
    pc --profile live --profile tools down -v --remove-orphans -t 5 >/dev/null 2>&1
    # Whatever compose left (an interrupted `up`): by the project's label.
    local ids
    ids=$("$DOCKER" ps -aq --filter "label=com.docker.compose.project=$project")
    [[ -n $ids ]] && "$DOCKER" rm -f $ids >/dev/null 2>&1
    ids=$("$DOCKER" network ls -q --filter "label=com.docker.compose.project=$project")
    [[ -n $ids ]] && "$DOCKER" network rm $ids >/dev/null 2>&1
    if ((!own_daemon)); then
      ((${#tagged[@]})) && "$DOCKER" rmi -f "${tagged[@]}" >/dev/null 2>&1
      ((imported_base)) && "$DOCKER" rmi debian:12 >/dev/null 2>&1
    fi
  fi
  if [[ -n $dockerd_pid ]]; then
    kill -TERM "$dockerd_pid" 2>/dev/null
    for _ in $(seq 150); do kill -0 "$dockerd_pid" 2>/dev/null || break; sleep 0.2; done
    kill -KILL "$dockerd_pid" 2>/dev/null
    wait "$dockerd_pid" 2>/dev/null
    # Its containerd (a child it stops) and any mount left under its directories.
    findmnt -rn -o TARGET | grep -E "^($WORK|${cache:-$WORK}/docker)/" | sort -r | xargs -r umount -l 2>/dev/null
  fi
  ((fw_rule)) && iptables -D FORWARD -i br-+ -o br-+ -j ACCEPT 2>/dev/null
  local k
  for k in "${!sysctl_before[@]}"; do
    if [[ $(sysctl -n "$k" 2>/dev/null) != "${sysctl_before[$k]}" ]]; then
      echo "restoring $k = ${sysctl_before[$k]}"
      sysctl -qw "$k=${sysctl_before[$k]}"
    fi
  done
  if [[ -f $WORK/iptables.before ]] && ! diff -q <(iptables_rules) "$WORK/iptables.before" >/dev/null; then
    echo "WARNING: the host's iptables changed during the test; restoring the saved rules"
    iptables-restore <"$WORK/iptables.before"
  fi
  rm -rf "$WORK"
  exit $rc
}
trap cleanup EXIT

# ---- 1. a Docker engine -------------------------------------------------------------------------
if ! engine_answers; then
  [[ $(id -u) -eq 0 ]] || skip "no Docker engine answers (DOCKER_HOST, /var/run/docker.sock) and starting one needs root"
  missing=()
  command -v dockerd >/dev/null || missing+=(docker.io)
  [[ -x /usr/bin/docker ]] || missing+=(docker.io)
  command -v docker-compose >/dev/null || missing+=(docker-compose)
  command -v debootstrap >/dev/null || missing+=(debootstrap)
  command -v iptables >/dev/null || missing+=(iptables)
  if ((${#missing[@]})); then
    command -v apt-get >/dev/null || skip "no dockerd, and no apt-get to install docker.io"
    say "installing ${missing[*]} (apt-get)"
    # Debian's packages start their services unless policy-rc.d says no: this test starts its own.
    policy=0
    if [[ ! -e /usr/sbin/policy-rc.d ]]; then printf '#!/bin/sh\nexit 101\n' >/usr/sbin/policy-rc.d; chmod 755 /usr/sbin/policy-rc.d; policy=1; fi
    rc=0
    apt-get update -qq >"$WORK/apt.log" 2>&1 || true
    DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends $(printf '%s\n' "${missing[@]}" | sort -u) \
      >>"$WORK/apt.log" 2>&1 || rc=$?
    ((policy)) && rm -f /usr/sbin/policy-rc.d
    ((rc == 0)) || { tail -5 "$WORK/apt.log"; skip "apt-get could not install ${missing[*]}"; }
  fi
  DOCKER=/usr/bin/docker
  for k in net.ipv4.ip_forward net.bridge.bridge-nf-call-iptables net.bridge.bridge-nf-call-ip6tables net.bridge.bridge-nf-call-arptables; do
    v=$(sysctl -n "$k" 2>/dev/null) && sysctl_before[$k]=$v
  done
  iptables_rules >"$WORK/iptables.before" || rm -f "$WORK/iptables.before"
  dd=${cache:-$WORK}/docker
  mkdir -p "$dd"
  export DOCKER_HOST=unix://$WORK/docker.sock
  say "starting a private dockerd (state in $dd)"
  dockerd --data-root "$dd/data" --exec-root "$WORK/exec" --pidfile "$WORK/dockerd.pid" -H "$DOCKER_HOST" \
    --iptables=false --ip-forward=false --ip-masq=false --bridge=none --log-level=warn >"$WORK/dockerd.log" 2>&1 &
  dockerd_pid=$!
  own_daemon=1
  for _ in $(seq 60); do
    engine_answers && break
    kill -0 "$dockerd_pid" 2>/dev/null || break
    sleep 0.5
  done
  if ! engine_answers; then
    tail -n 5 "$WORK/dockerd.log"
    skip "dockerd cannot run here (its last lines above)"
  fi
  # With bridge-nf-call-iptables on, frames between two containers on one bridge traverse this
  # namespace's FORWARD chain: let them pass if a policy or rule here would drop them.
  if [[ ${sysctl_before[net.bridge.bridge-nf-call-iptables]:-0} == 1 ]] \
    && [[ $(iptables -S FORWARD 2>/dev/null) != "-P FORWARD ACCEPT" ]]; then
    iptables -I FORWARD -i br-+ -o br-+ -j ACCEPT && fw_rule=1
  fi
fi
if "$DOCKER" compose version >/dev/null 2>&1; then
  COMPOSE_V2=1
elif ! command -v docker-compose >/dev/null; then
  skip "neither \`docker compose\` (v2) nor docker-compose (v1) is installed"
fi
say "engine: $("$DOCKER" version -f '{{.Server.Version}}'), compose: $(compose version --short 2>/dev/null || compose version | head -1)"
# Our daemon has no default bridge: every `docker build` and `docker run` says which network.
[[ $own_daemon == 1 ]] && build_net=(--network host) || build_net=()

# ---- 2. the debian:12 base image ----------------------------------------------------------------
if ! "$DOCKER" image inspect debian:12 >/dev/null 2>&1; then
  if timeout 120 "$DOCKER" pull -q debian:12 >"$WORK/pull.log" 2>&1; then
    say "pulled debian:12"
  else
    say "debian:12 cannot be pulled ($(tail -1 "$WORK/pull.log")): making it with debootstrap"
    command -v debootstrap >/dev/null || skip "debian:12 cannot be pulled and debootstrap is not installed"
    [[ $(id -u) -eq 0 ]] || skip "debian:12 cannot be pulled and debootstrap needs root"
    tarball=${cache:+$cache/debian12-rootfs.tar}
    if [[ -z $tarball || ! -s $tarball ]]; then
      # The mirrors this machine's apt uses: one-line sources.list entries and deb822 .sources.
      read -r mirror security < <(cat /etc/apt/sources.list /etc/apt/sources.list.d/*.list /etc/apt/sources.list.d/*.sources 2>/dev/null | awk '
        /^[ \t]*deb[ \t]/ { sub(/\[[^]]*\]/, ""); if ($3 == "bookworm" && !m) m = $2; if ($3 == "bookworm-security" && !s) s = $2 }
        /^URIs:/ { u = $2 } /^Suites:/ { for (i = 2; i <= NF; i++) { if ($i == "bookworm" && !m) m = u; if ($i == "bookworm-security" && !s) s = u } }
        /^[ \t]*$/ { u = "" }
        END { print (m ? m : "http://deb.debian.org/debian"), s }')
      say "debootstrap bookworm from $mirror"
      rootfs=$WORK/rootfs
      t0=$SECONDS
      debootstrap --variant=minbase bookworm "$rootfs" "$mirror" >"$WORK/debootstrap.log" 2>&1 \
        || fail "debootstrap failed: $(tail -3 "$WORK/debootstrap.log")"
      {
        echo "deb $mirror bookworm main"
        echo "deb $mirror bookworm-updates main"
        [[ -n $security ]] && echo "deb $security bookworm-security main"
      } >"$rootfs/etc/apt/sources.list"
      rm -rf "$rootfs"/var/cache/apt/archives/*.deb "$rootfs"/var/cache/apt/*.bin "$rootfs"/var/lib/apt/lists/*
      tarball=${tarball:-$WORK/debian12-rootfs.tar}
      tar -C "$rootfs" -cf "$tarball" .
      rm -rf "$rootfs"
      say "debootstrap: $((SECONDS - t0)) s"
    fi
    "$DOCKER" import -c 'CMD ["bash"]' - debian:12 <"$tarball" >/dev/null
    imported_base=1
  fi
fi

# ---- 3. the image -------------------------------------------------------------------------------
say "docker build -f docker/Dockerfile -t $image $root"
t0=$SECONDS
[[ -z $cache ]] && tagged+=("$image")
DOCKER_BUILDKIT=0 "$DOCKER" build "${build_net[@]}" -f "$root/docker/Dockerfile" -t "$image" "$root" >"$WORK/build.log" 2>&1 \
  || fail "docker build failed"
build_s=$((SECONDS - t0))
# The builder stage's layers get a name too, so that the cleanup removes them (all cache hits).
[[ -z $cache ]] && tagged+=("$image-builder")
DOCKER_BUILDKIT=0 "$DOCKER" build "${build_net[@]}" -q --target builder -f "$root/docker/Dockerfile" -t "$image-builder" "$root" >/dev/null
size=$("$DOCKER" image inspect -f '{{.Size}}' "$image")
say "image $image: $((size / 1000000)) MB, built in $build_s s"
((size < 400000000)) || fail "the image is $((size / 1000000)) MB (target: under 400 MB)"

# ---- 4. the lockstep mission --------------------------------------------------------------------
export ESCORT_IMAGE=$image ESCORT_OUT=$WORK/out ESCORT_USER=1000:1000
mkdir -p "$ESCORT_OUT"
[[ $(id -u) -eq 0 ]] && chown 1000:1000 "$ESCORT_OUT" || ESCORT_USER="$(id -u):$(id -g)"
"$DOCKER" run --rm --network none -u "$ESCORT_USER" -v "$ESCORT_OUT:/out" "$image" \
  escort-sim -q --scouts 3 --seed 1 --report /out/sim.json >/dev/null
world_rc() {  # world_rc CONTAINER SECONDS: its exit code once it exits (124: still running)
  local out
  out=$(timeout "$2" "$DOCKER" wait "$1") || { echo 124; return; }
  echo "$out"
}
say "lockstep mission (compose up: world, convoy, scout1-3)"
t0=$SECONDS
pc up -d --no-build >"$WORK/lockstep-up.log" 2>&1 || fail "compose up: $(tail -3 "$WORK/lockstep-up.log")"
wcid=$(pc ps -q world)
[[ -n $wcid ]] || fail "no world container"
rc=$(world_rc "$wcid" 300)
pc logs --no-color >"$WORK/lockstep.log" 2>&1 || true
((rc == 0)) || fail "escort-world exited $rc"
say "lockstep mission: $((SECONDS - t0)) s"
cmp "$ESCORT_OUT/sim.json" "$ESCORT_OUT/report.json" || {
  diff "$ESCORT_OUT/sim.json" "$ESCORT_OUT/report.json" | head -20
  fail "the compose mission's report differs from escort-sim --scouts 3 --seed 1"
}
[[ -s $ESCORT_OUT/mission.png ]] || fail "no picture"
[[ $(stat -c %u "$ESCORT_OUT/report.json") == "${ESCORT_USER%%:*}" ]] || fail "report.json is not owned by $ESCORT_USER"
say "the compose report is byte-identical to escort-sim's"
pc down -t 5 >/dev/null 2>&1

# ---- 5. the watchable mission, a scout killed ---------------------------------------------------
export ESCORT_RATE=${ESCORT_RATE:-25}
say "live mission at $ESCORT_RATE ticks/s (compose --profile live up world-live), scout2 killed"
t0=$SECONDS
live() { pc --profile live "$@"; }
live up -d --no-build world-live >"$WORK/live-up.log" 2>&1 || fail "compose up world-live: $(tail -3 "$WORK/live-up.log")"
wcid=$(live ps -q world-live)
s2cid=$(live ps -q scout2)
[[ -n $wcid && -n $s2cid ]] || fail "no world-live or scout2 container"
seen() { grep -q -- "$2" <<<"$("$DOCKER" logs "$1" 2>&1)"; }  # seen CONTAINER TEXT
for _ in $(seq 120); do seen "$s2cid" "in the roster" && break; sleep 0.5; done
seen "$s2cid" "in the roster" || fail "scout 2 never joined"
sleep 2
live kill -s KILL scout2 >/dev/null 2>&1 || fail "compose kill -s KILL scout2"
for _ in $(seq 60); do seen "$wcid" "escort-scout-2 lost" && break; sleep 0.5; done
seen "$wcid" "escort-scout-2 lost" || { live logs --no-color >"$WORK/live.log" 2>&1; fail "the world did not log scout 2 lost"; }
rc=$(world_rc "$wcid" 600)
live logs --no-color >"$WORK/live.log" 2>&1 || true
((rc == 0)) || fail "escort-world (live) exited $rc"
grep -q '"outcome": "goal_reached"' "$ESCORT_OUT/live.json" || fail "live mission: $(head -3 "$ESCORT_OUT/live.json")"
say "live mission: scout 2 lost, goal reached ($(grep -o '"ticks": [0-9]*' "$ESCORT_OUT/live.json"), $((SECONDS - t0)) s)"
echo "ok"
