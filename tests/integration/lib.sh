# Shared helpers of escort's process tests (bash). Every process a test starts is recorded by
# PID and stopped on exit, whatever happens; nothing is ever killed by name.
set -euo pipefail
BIN=${ESCORT_BIN:?ESCORT_BIN must point at build/bin}
export ESCORT_DOMAIN=${ESCORT_DOMAIN:?each test sets its own DDS domain}
WORK=$(mktemp -d "${TMPDIR:-/tmp}/escort-test.XXXXXX")
PIDS=()

start() {  # start NAME CMD...: runs CMD in the background, output to $WORK/NAME.log
  local name=$1; shift
  "$@" >"$WORK/$name.log" 2>&1 &
  PIDS+=($!)
  echo "started $name (pid $!): $*"
}

cleanup() {
  local rc=$?
  for pid in "${PIDS[@]:-}"; do
    [[ -n $pid ]] && kill -TERM "$pid" 2>/dev/null || true
  done
  for pid in "${PIDS[@]:-}"; do
    [[ -n $pid ]] || continue
    for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    # Alive 5 s after SIGTERM: its threads are blocked somewhere; their stacks say where.
    if kill -0 "$pid" 2>/dev/null && command -v gdb >/dev/null; then
      timeout 30 gdb -p "$pid" -batch -ex "thread apply all bt 25" 2>/dev/null |
        grep -E '^Thread|^#[0-9]+ .*(escort|fastrtps|fastdds|pthread|futex|lock|wait)' >"$WORK/stuck-$pid.stacks" || true
    fi
    kill -KILL "$pid" 2>/dev/null || true
  done
  # SIGKILLed participants leave shared-memory files: remove those that no process holds.
  "$BIN/escort-launch" --clean-shm -q >/dev/null 2>&1 || true
  # A test may define extra_cleanup (after its processes are gone; its status is ignored).
  if [[ $(type -t extra_cleanup) == function ]]; then extra_cleanup || true; fi
  if ((rc != 0)); then
    for f in "$WORK"/*.log; do [[ -f $f ]] && { echo "---- $f"; tail -n 40 "$f"; }; done
    for f in "$WORK"/stuck-*.stacks; do [[ -s $f ]] && { echo "---- $f (threads of a process that ignored SIGTERM)"; cat "$f"; }; done
  fi
  rm -rf "$WORK"
  exit $rc
}
trap cleanup EXIT

fail() { echo "FAIL: $*" >&2; exit 1; }

# The waits below scale by ESCORT_TIME_SCALE (an integer; make test-asan sets it: sanitized
# programs run several times slower).
TIME_SCALE=${ESCORT_TIME_SCALE:-1}

wait_pid() {  # wait_pid PID SECONDS: waits for PID to exit, returns its exit code (124 on timeout)
  local pid=$1 secs=$(($2 * TIME_SCALE))
  for _ in $(seq $((secs * 10))); do
    if ! kill -0 "$pid" 2>/dev/null; then
      wait "$pid" && return 0 || return $?
    fi
    sleep 0.1
  done
  return 124
}

wait_log() {  # wait_log FILE PATTERN SECONDS [GREP-OPTION]: waits until FILE has a line matching PATTERN
  local file=$1 pattern=$2 secs=$(($3 * TIME_SCALE)) opt=${4:--G}
  for _ in $(seq $((secs * 10))); do
    grep -q "$opt" -- "$pattern" "$file" 2>/dev/null && return 0
    sleep 0.1
  done
  return 1
}

wait_log_re() { wait_log "$1" "$2" "$3" -E; }  # the same with an extended regex

wait_for() {  # wait_for SECONDS CMD...: runs CMD every 0.1 s until it succeeds; 1 if it never did
  local until=$((SECONDS + $1 * TIME_SCALE)); shift
  until "$@"; do
    ((SECONDS < until)) || return 1
    sleep 0.1
  done
}

udp_ports() {  # udp_ports PID: the UDP ports PID has bound (its participant's unicast ports among them)
  ss -Hulpn 2>/dev/null | awk -v p="pid=$1," 'index($0, p) { n = split($4, a, ":"); print a[n] }' | sort -u
}

has_participant() { [[ -n $(udp_ports "$1") ]]; }  # has_participant PID: PID's DDS participant is up

# secure_launch REPORT LOGS LAUNCHLOG ARGS...: escort-launch ARGS with a 120 s bound, once: a secure
# join that stalls fails the test (issue 17: robots now join again when a handshake sticks).
secure_launch() {
  local report=$1 logs=$2 log=$3
  shift 3
  rm -rf "$logs"
  timeout -k 10 120 "$BIN/escort-launch" "$@" --report "$report" --logs "$logs" >"$log" 2>&1
}
