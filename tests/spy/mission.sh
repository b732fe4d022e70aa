# Shared by the spy tests: a long mission (world, convoy, N scouts) that the spy watches.
# mission SCOUTS [WORLD-ARGS...]: starts it; sets WORLD, CONVOY and SCOUT[i] to the PIDs.
source "$(dirname "${BASH_SOURCE[0]}")/../integration/lib.sh"
LONG=(--set map.height=8000 --set convoy.v_convoy=0.05 --set mission.max_ticks=200000)
declare -A SCOUT
mission() {
  local n=$1; shift
  start world "$BIN/escort-world" --scouts "$n" "${LONG[@]}" --set mission.scouts="$n" "$@"
  WORLD=${PIDS[-1]}
  start convoy "$BIN/escort-convoy" "${LONG[@]}" --set mission.scouts="$n"
  CONVOY=${PIDS[-1]}
  for i in $(seq "$n"); do
    start "scout$i" "$BIN/escort-scout" --id "$i" "${LONG[@]}" --set mission.scouts="$n"
    SCOUT[$i]=${PIDS[-1]}
  done
}
