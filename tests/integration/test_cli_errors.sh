#!/usr/bin/env bash
# Every program: clear --help (exit 0), and exit code 2 with a message naming the fault on bad input.
source "$(dirname "$0")/lib.sh"

expect() {  # expect CODE PATTERN CMD...
  local code=$1 pattern=$2; shift 2
  local rc=0
  "$@" >"$WORK/out" 2>&1 || rc=$?
  ((rc == code)) || fail "'$*' exited $rc, expected $code: $(cat "$WORK/out")"
  grep -q -- "$pattern" "$WORK/out" || fail "'$*' did not print '$pattern': $(cat "$WORK/out")"
}

for prog in escort-map escort-spy escort-sim escort-world escort-convoy escort-scout escort-launch escort-ctl; do
  expect 0 "Usage" "$BIN/$prog" --help
  expect 2 "" "$BIN/$prog" --no-such-flag
done
expect 2 "no such map file" "$BIN/escort-map" info "$WORK/missing.png"
expect 2 "unknown configuration key 'bogus.key'" "$BIN/escort-map" generate --set bogus.key=1 -o "$WORK/m.png"
expect 2 "an integer in \[16, 8000\]" "$BIN/escort-map" generate --set map.width=5 -o "$WORK/m.png"
expect 2 "cannot open configuration file" "$BIN/escort-map" generate --config "$WORK/none.yaml" -o "$WORK/m.png"
expect 2 "unknown topic" "$BIN/escort-spy" echo nothing
expect 2 "out of range" "$BIN/escort-spy" --domain 999 echo pose
ESCORT_DOMAIN=abc expect 2 "ESCORT_DOMAIN" "$BIN/escort-spy" echo pose
expect 2 "--id is required" "$BIN/escort-scout"
expect 2 "scout.v_scout" "$BIN/escort-scout" --id 1 --set scout.v_scout=99
expect 2 "unknown configuration key" "$BIN/escort-world" --set nope=1
expect 2 "no such map file" "$BIN/escort-world" --map "$WORK/none.png"
expect 2 "expected ID@TICK" "$BIN/escort-launch" --kill 3 --scouts 4
expect 2 "expected ID@TICK" "$BIN/escort-launch" --kill 9@10 --scouts 4
expect 2 "no such map file" "$BIN/escort-sim" --map "$WORK/none.png"
expect 2 "only weights" "$BIN/escort-ctl" --wait 0.1 set convoy.v_convoy=2
# escort-sim end to end on a small mission: a report with the outcome.
rc=0; "$BIN/escort-sim" -q --set mission.max_ticks=30 --report "$WORK/r.json" >/dev/null || rc=$?
((rc == 1)) || fail "a timed-out mission must exit 1, got $rc"
grep -q '"outcome": "timeout"' "$WORK/r.json" || fail "no timeout outcome in the report"

# The map tool end to end: generate, info, render; same seed, same bytes.
"$BIN/escort-map" generate --seed 5 -o "$WORK/a.png" >/dev/null
"$BIN/escort-map" generate --seed 5 -o "$WORK/b.png" >/dev/null
cmp -s "$WORK/a.png" "$WORK/b.png" || fail "same seed gave different files"
"$BIN/escort-map" info "$WORK/a.png" >"$WORK/info.json"
grep -q '"width": 250' "$WORK/info.json" || fail "info: $(cat "$WORK/info.json")"
grep -q '"height": 1000' "$WORK/info.json" || fail "info: $(cat "$WORK/info.json")"
"$BIN/escort-map" render "$WORK/a.png" -o "$WORK/view.png" >/dev/null
[[ -s $WORK/view.png ]] || fail "render wrote nothing"
echo "ok"
