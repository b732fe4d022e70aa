#!/usr/bin/env bash
# /dev/shm does not grow across missions while an observer stays attached: three missions with an
# escort-spy (UDP, its default) attached across them, then two with a spy on shared memory (as an
# outsider's participant may be: Fast DDS 2.9 keeps every port it wrote to open until it exits,
# and the launcher removes the mission's ports that no listener holds). Runs in a mount namespace
# of its own with a private /dev/shm (other tests' files are not counted), so it needs root.
if [[ -z ${ESCORT_SHM_NS:-} ]]; then
  if [[ $(id -u) -ne 0 ]] || ! command -v unshare >/dev/null; then
    echo "SKIP: needs root and unshare for a private /dev/shm"
    exit 77
  fi
  export ESCORT_SHM_NS=1
  exec unshare -m --propagation private bash -c 'mount -t tmpfs -o size=256m tmpfs /dev/shm && exec bash "$0"' "$0"
fi
source "$(dirname "$0")/lib.sh"
count() { ls /dev/shm | grep -cE '^(sem\.)?fastrtps_|^fast_datasharing_' || true; }
missions() {  # missions FIRST LAST: one small mission each, seeds FIRST..LAST; /dev/shm must not grow
  local m n base
  base=$(count)
  for m in $(seq "$1" "$2"); do
    "$BIN/escort-launch" -q --scouts 3 --seed "$m" --set map.width=100 --set map.height=120 \
      --report "$WORK/r$m.json" --logs "$WORK/logs$m" >"$WORK/launch$m.log" 2>&1 || fail "mission $m: $(tail -3 "$WORK/launch$m.log")"
    n=$(count)
    ((n <= base)) || fail "mission $m left $((n - base)) files in /dev/shm: $(ls /dev/shm | tr '\n' ' ')"
    echo "mission $m: /dev/shm $base -> $n files"
  done
}
(($(count) == 0)) || fail "the private /dev/shm is not empty"
start spy "$BIN/escort-spy" hz clock --seconds 900
wait_for 20 has_participant "${PIDS[-1]}" || fail "the spy has no participant"
missions 1 3
start shmspy env ESCORT_TRANSPORT=shm "$BIN/escort-spy" hz clock --seconds 900
wait_for 20 has_participant "${PIDS[-1]}" || fail "the shared-memory spy has no participant"
missions 4 5
for pid in "${PIDS[@]}"; do kill -TERM "$pid"; done
for pid in "${PIDS[@]}"; do wait_pid "$pid" 10 || true; done
((n = $(count), n == 0)) || fail "the spies left $n files in /dev/shm: $(ls /dev/shm | tr '\n' ' ')"
echo "ok"
