#!/usr/bin/env bash
# escort-spy list and echo against a live mission (world, convoy, 2 scouts, lockstep):
# - list: every topic with the writer and reader counts the code creates (world_app.cpp,
#   convoy_app.cpp, robot_link.cpp), every process with its host and pid;
# - echo --json --count 5: 5 parseable lines; --filter selects only matching samples; --field
#   prints only that field; --info adds writer GUID and sequence number; a bad filter: exit 2 with
#   the position.
source "$(dirname "$0")/mission.sh"
mission 2
"$BIN/escort-spy" wait 20 --timeout 60 >/dev/null || fail "the mission did not reach tick 20"

"$BIN/escort-spy" list --json --seconds 3 >"$WORK/list.json" || fail "escort-spy list failed"
count() {  # count TOPIC writers|readers
  python3 -c 'import json,sys; d=json.load(open(sys.argv[1])); print(next((t[sys.argv[3]] for t in d["topics"] if t["topic"]==sys.argv[2]), -1))' \
    "$WORK/list.json" "$1" "$2"
}
# topic: writers readers (world without --picture; convoy reads and echoes params; a robot writes
# escort/rejections only once it refused a sample)
for row in "escort/clock 1 3" "escort/terrain 1 3" "escort/intruders 1 0" "escort/status 1 0" "escort/pose 3 2" \
  "escort/report 2 1" "escort/team 1 1" "escort/plan 1 0" "escort/params 1 1" "escort/mission 1 3" \
  "escort/belief 1 1" "escort/belief_record 1 1" "escort/rejections 0 1"; do
  read -r topic w r <<<"$row"
  [[ $(count "$topic" writers) == "$w" && $(count "$topic" readers) == "$r" ]] ||
    fail "$topic: $(count "$topic" writers) writers, $(count "$topic" readers) readers; expected $w, $r: $(cat "$WORK/list.json")"
done
(($(jq '.topics | length' "$WORK/list.json") == 13)) || fail "list: not the 13 topics: $(cat "$WORK/list.json")"
echo "list: every topic with the expected writers and readers"
for pid in "$WORLD" "$CONVOY" "${SCOUT[1]}" "${SCOUT[2]}"; do
  python3 - "$WORK/list.json" "$pid" "$(hostname)" <<'PY' || fail "process $pid not listed with its host: $(cat "$WORK/list.json")"
import json, sys
d = json.load(open(sys.argv[1]))
assert any(p["pid"] == int(sys.argv[2]) and p["host"] == sys.argv[3] and p["name"].startswith("escort-") for p in d["participants"])
PY
done
"$BIN/escort-spy" list --qos --seconds 2 >"$WORK/qos.txt" || fail "list --qos failed"
grep -q "W escort-scout-1 .*RELIABLE.*TRANSIENT_LOCAL.*deadline 2 s.*MANUAL_BY_TOPIC 1 s.*lease 1 s" "$WORK/qos.txt" ||
  fail "list --qos lacks the pose writer's QoS: $(cat "$WORK/qos.txt")"

"$BIN/escort-spy" echo report --json --count 5 --timeout 20 >"$WORK/echo.jsonl" || fail "echo --json failed"
(($(wc -l <"$WORK/echo.jsonl") == 5)) || fail "echo --count 5 printed $(wc -l <"$WORK/echo.jsonl") lines"
python3 -c 'import json,sys; [json.loads(l) for l in open(sys.argv[1])]' "$WORK/echo.jsonl" || fail "not JSON lines"
echo "echo --json --count 5: 5 JSON lines"

"$BIN/escort-spy" echo report --json --count 20 --timeout 20 --filter 'robot_id == 2 && tick > 5' >"$WORK/filter.jsonl" ||
  fail "echo --filter failed"
python3 - "$WORK/filter.jsonl" <<'PY' || fail "--filter let other samples through: $(head -3 "$WORK/filter.jsonl")"
import json, sys
lines = [json.loads(l) for l in open(sys.argv[1])]
assert len(lines) == 20 and all(l["robot_id"] == 2 and l["tick"] > 5 for l in lines)
PY
"$BIN/escort-spy" echo report --count 20 --timeout 20 --filter 'robot_id == 1' --field pose.x >"$WORK/field.txt" ||
  fail "echo --field failed"
grep -qvE '^-?[0-9.e+-]+$' "$WORK/field.txt" && fail "--field printed more than the field: $(head -3 "$WORK/field.txt")"
(($(wc -l <"$WORK/field.txt") == 20)) || fail "--field: $(wc -l <"$WORK/field.txt") lines"
echo "echo --filter and --field: only the matching samples, only the field"

"$BIN/escort-spy" echo pose --count 1 --timeout 20 --info >"$WORK/human.txt" || fail "echo (human) failed"
grep -qE '^# escort/pose  source [0-9T:.-]+Z  writer [0-9a-f.]+\|[0-9a-f.]+  seq [0-9]+$' "$WORK/human.txt" &&
  grep -q '^robot_id: ' "$WORK/human.txt" && grep -q '^---$' "$WORK/human.txt" ||
  fail "the human-readable form with --info: $(cat "$WORK/human.txt")"

rc=0; "$BIN/escort-spy" echo pose --filter 'robot_id == 3 &&' >"$WORK/bad.txt" 2>&1 || rc=$?
((rc == 2)) && grep -q "position 16" "$WORK/bad.txt" || fail "a bad filter: exit $rc: $(cat "$WORK/bad.txt")"
echo "ok"
