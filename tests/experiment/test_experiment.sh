#!/usr/bin/env bash
# escort-experiment end to end on a small study (2 weights x 2 team sizes x 3 repeats, a 40 x 100 map):
#   test_experiment.sh run|resume|shards|plot|determinism|bad_spec
set -euo pipefail
BIN=${ESCORT_BIN:?ESCORT_BIN must point at build/bin}
EXP="$BIN/escort-experiment"
CASE=${1:?usage: test_experiment.sh CASE}
WORK=$(mktemp -d "${TMPDIR:-/tmp}/escort-experiment-test.XXXXXX")
PIDS=()
cleanup() {
  local rc=$?
  for pid in "${PIDS[@]:-}"; do [[ -n $pid ]] && kill -KILL "$pid" 2>/dev/null || true; done
  rm -rf "$WORK"
  exit $rc
}
trap cleanup EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
cd "$WORK"

# study NAME KEY VALUES [MAX_TICKS] [HEIGHT]: a small spec of the paper's kind.
study() {
  cat >"$1.yaml" <<SPEC
study: $1
repeats: 3
fixed:
  map.width: 40
  map.height: ${5:-100}
  mission.max_ticks: ${4:-150}
  intruders.count: 4
linked:
  scout.r_scout_detect: "3 * scout.r_scout"
sweep:
  $2: $3
team_sizes: [0, 2]
SPEC
}
study intruder_avoidance weights.distance_transform "[0, 2]"

rows() { tail -n +2 "$1/missions.csv" | wc -l; }
# The rows without their timing columns (wall_s and time.*, the last 7), sorted.
results() { tail -n +2 "$1/missions.csv" | rev | cut -d, -f8- | rev | sort; }
# The (cell, repeat) of every row: the columns up to "repeat".
keys() {
  local n
  n=$(head -1 "$1/missions.csv" | tr , '\n' | grep -n -x repeat | cut -d: -f1)
  tail -n +2 "$1/missions.csv" | cut -d, -f1-"$n" | sort
}
no_duplicates() { [[ -z $(keys "$1" | uniq -d) ]] || fail "$1: duplicated (cell, repeat): $(keys "$1" | uniq -d | head -3)"; }

case $CASE in
run)
  "$EXP" run intruder_avoidance.yaml --out a --jobs 2 >run.log 2>&1 || { cat run.log; fail "run exited $?"; }
  [[ $(rows a) == 12 ]] || fail "expected 12 rows, got $(rows a)"
  no_duplicates a
  head -1 a/missions.csv | grep -q '^weights.distance_transform,scout.r_scout_detect,mission.scouts,repeat,seed,outcome,' ||
    fail "header: $(head -1 a/missions.csv)"
  for col in convoy_path_length convoy_contacts scout_contacts scout_contacts_per_scout street_deviations \
    trajectory_digest wall_s; do
    head -1 a/missions.csv | tr , '\n' | grep -q -x "$col" || fail "no column $col"
  done
  [[ $(cut -d, -f2 a/missions.csv | tail -n +2 | sort -u) == 90 ]] || fail "r_scout_detect is not linked to 3 r_scout"
  grep -q '^0,90,2,convoy_path_length,3,' a/summary.csv || fail "summary: $(head -3 a/summary.csv)"
  [[ $(tail -n +2 a/summary.csv | cut -d, -f1,3 | sort -u | wc -l) == 4 ]] || fail "summary has not 4 cells"
  # Run again: everything is done, nothing is added.
  "$EXP" run intruder_avoidance.yaml --out a --jobs 2 >again.log 2>&1 || fail "second run exited $?"
  [[ $(rows a) == 12 ]] || fail "a second run added rows"
  grep -q '12 missions done, 0 to run' again.log || fail "$(cat again.log)"
  ;;
resume)
  # Longer missions, one worker: SIGKILL the run once some rows are in, then resume.
  study intruder_avoidance weights.distance_transform "[0, 2]" 400 300
  "$EXP" run intruder_avoidance.yaml --out full --jobs 2 -q || fail "full run"
  "$EXP" run intruder_avoidance.yaml --out cut --jobs 1 >cut.log 2>&1 &
  pid=$!
  PIDS+=($pid)
  for _ in $(seq 300); do [[ -f cut/missions.csv && $(rows cut) -ge 3 ]] && break; sleep 0.02; done
  kill -KILL $pid
  wait $pid 2>/dev/null || true
  before=$(rows cut)
  echo "killed after $before rows"
  ((before < 12)) || echo "note: the run had finished before the kill"
  printf '2,90,2,1,2,goal_rea' >>cut/missions.csv  # a torn last line, as a crash mid-write would leave
  "$EXP" run intruder_avoidance.yaml --out cut --jobs 2 >resume.log 2>&1 || { cat resume.log; fail "resume"; }
  grep -q 'torn last line' resume.log || fail "the torn line was not reported"
  grep -q "$before missions done, $((12 - before)) to run" resume.log || fail "$(cat resume.log)"
  [[ $(rows cut) == 12 ]] || fail "expected 12 rows after the resume, got $(rows cut)"
  no_duplicates cut
  diff <(results full) <(results cut) || fail "a resumed study differs from one run"
  ;;
shards)
  "$EXP" run intruder_avoidance.yaml --out one --jobs 2 -q || fail "one run"
  "$EXP" run intruder_avoidance.yaml --out s1 --shard 1/2 --jobs 1 -q || fail "shard 1"
  "$EXP" run intruder_avoidance.yaml --out s2 --shard 2/2 --jobs 1 -q || fail "shard 2"
  [[ $(rows s1) == 6 && $(rows s2) == 6 ]] || fail "shards of $(rows s1) and $(rows s2) rows"
  [[ -z $(comm -12 <(keys s1) <(keys s2)) ]] || fail "the shards overlap"
  "$EXP" summarize s1 s2 --out merged || fail "summarize"
  cmp one/summary.csv merged/summary.csv || fail "merged shards' summary differs from one run's"
  diff <(results one) <(results merged) || fail "merged missions differ"
  "$EXP" summarize s1 s2 >/dev/null 2>&1 && fail "summarize of several directories without --out"
  "$EXP" run intruder_avoidance.yaml --out bad --shard 3/2 >/dev/null 2>&1 && fail "--shard 3/2 accepted"
  [[ ! -e bad ]] || fail "a bad --shard wrote bad/"
  ;;
plot)
  study sensor_range scout.r_scout "[20, 30]"
  study street_preference weights.traversability "[0, 4]"
  for s in intruder_avoidance sensor_range street_preference; do
    "$EXP" run $s.yaml --out $s --jobs 2 -q || fail "run $s"
    "$EXP" plot $s >$s.plots || fail "plot $s"
  done
  [[ $(cut -d, -f2 sensor_range/missions.csv | tail -n +2 | sort -u | tr '\n' ' ') == "60 90 " ]] ||
    fail "sensor_range: r_scout_detect is not 3 r_scout"
  expect() {  # expect STUDY PNG...
    local s=$1; shift
    [[ $(wc -l <$s.plots) == $# ]] || fail "$s: $(cat $s.plots)"
    for f in "$@"; do
      [[ -s $s/plots/$f ]] || fail "$s: no $f"
      [[ $(head -c 8 $s/plots/$f | od -An -tx1 | tr -d ' \n') == 89504e470d0a1a0a ]] || fail "$f is not a PNG"
    done
  }
  expect intruder_avoidance fig13_path_length.png fig14_convoy_contacts.png fig15_scout_contacts.png
  expect sensor_range fig16_path_length.png fig17_convoy_contacts.png fig18_scout_contacts.png
  expect street_preference fig19_path_length.png fig20_convoy_contacts.png fig21_scout_contacts.png \
    fig22_street_deviations.png
  grep -q "Fig. 22" street_preference/plots/fig22_street_deviations.gp || fail "fig. 22 untitled"
  ;;
determinism)
  "$EXP" run intruder_avoidance.yaml --out x --jobs 2 -q || fail "run x"
  "$EXP" run intruder_avoidance.yaml --out y --jobs 1 -q || fail "run y"
  diff <(results x) <(results y) || fail "the same spec and seeds gave other rows"
  cmp x/summary.csv y/summary.csv || fail "the same spec gave another summary"
  # Paired: every cell of one repeat has the same seed.
  [[ $(tail -n +2 x/missions.csv | cut -d, -f4,5 | sort -u | wc -l) == 3 ]] || fail "seeds are not per repeat"
  # A worker reuses a repeat's map: the rows equal those of missions that each generate their own, also
  # when the swept key is a map key (each cell then has its own map).
  "$EXP" run intruder_avoidance.yaml --out z --jobs 1 -q --fresh-maps || fail "run z"
  diff <(results x) <(results z) || fail "reused maps gave other rows than fresh ones"
  study map_density map.building_density "[0.05, 0.25]"
  "$EXP" run map_density.yaml --out d1 --jobs 1 -q || fail "run d1"
  "$EXP" run map_density.yaml --out d2 --jobs 1 -q --fresh-maps || fail "run d2"
  diff <(results d1) <(results d2) || fail "a swept map key: reused maps gave other rows than fresh ones"
  digest=$(head -1 d1/missions.csv | tr , '\n' | grep -n -x trajectory_digest | cut -d: -f1)
  [[ $(tail -n +2 d1/missions.csv | cut -d, -f3,5,"$digest" | sort -u | wc -l) -gt 6 ]] ||
    fail "the swept map key did not change the missions"
  ;;
bad_spec)
  bad() {  # bad NAME EXPECTED-IN-MESSAGE: the spec NAME.yaml exits 2, names the file and EXPECTED, writes nothing
    local rc=0
    "$EXP" run "$1.yaml" --out "out_$1" >"$1.log" 2>&1 || rc=$?
    [[ $rc == 2 ]] || fail "$1: exit $rc, expected 2: $(cat "$1.log")"
    grep -q -F "$1.yaml" "$1.log" || fail "$1: the message does not name the file: $(cat "$1.log")"
    grep -q -F "$2" "$1.log" || fail "$1: the message does not name $2: $(cat "$1.log")"
    [[ ! -e out_$1 ]] || fail "$1: wrote out_$1"
  }
  sed 's/intruders.count: 4/intruders.cuont: 4/' intruder_avoidance.yaml >unknown_key.yaml
  bad unknown_key intruders.cuont
  sed 's/\[0, 2\]/[0, 2000]/' intruder_avoidance.yaml >out_of_range.yaml
  bad out_of_range weights.distance_transform
  sed 's/3 \* scout.r_scout/3 * scout.r_scoot/' intruder_avoidance.yaml >bad_link.yaml
  bad bad_link scout.r_scoot
  sed 's/\[0, 2\]/[]/' intruder_avoidance.yaml >empty_sweep.yaml
  bad empty_sweep weights.distance_transform
  sed 's/3 \* scout.r_scout/30 * scout.r_scout/' intruder_avoidance.yaml >linked_range.yaml
  bad linked_range scout.r_scout_detect
  sed 's/^repeats: 3/repeat: 3/' intruder_avoidance.yaml >top_key.yaml
  bad top_key repeat
  rc=0
  "$EXP" run intruder_avoidance.yaml --out o --set weights.nope=1 >set.log 2>&1 || rc=$?
  [[ $rc == 2 ]] && grep -q weights.nope set.log && [[ ! -e o ]] || fail "--set weights.nope: exit $rc"
  for sub in "" run summarize plot; do
    "$EXP" $sub --help >help.log || fail "$sub --help exited $?"
    grep -q -i usage help.log || fail "$sub --help: $(cat help.log)"
  done
  ;;
*) fail "unknown case $CASE" ;;
esac
echo "PASS: $CASE"
