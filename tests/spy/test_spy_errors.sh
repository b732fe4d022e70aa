#!/usr/bin/env bash
# escort-spy's bad input: exit 2 with what is allowed; --help on every command; no `pub` any more
# (escort-ctl's now: the spy never writes to a mission topic).
source "$(dirname "$0")/../integration/lib.sh"
expect() {  # expect CODE TEXT CMD...
  local code=$1 text=$2; shift 2
  local rc=0; "$@" >"$WORK/out.txt" 2>&1 || rc=$?
  ((rc == code)) && grep -q -- "$text" "$WORK/out.txt" || fail "$*: exit $rc (want $code, '$text'): $(cat "$WORK/out.txt")"
}
for cmd in list echo hz bw robots map qos-check wait; do
  expect 0 "Usage" "$BIN/escort-spy" "$cmd" --help
done
expect 2 "topics: clock terrain intruders pose report team plan params status" "$BIN/escort-spy" echo nothing
expect 2 "unknown topic 'nothing'" "$BIN/escort-spy" hz pose nothing
expect 2 "name one or more topics, or --all" "$BIN/escort-spy" bw
expect 2 "position 9" "$BIN/escort-spy" echo pose --filter 'robot_id = 3'
expect 2 "escort-ctl pub" "$BIN/escort-spy" pub pose --id 1
expect 2 "profile" "$BIN/escort-spy" --profile /nonexistent.xml list
printf '<dds><profiles/></dds>\n' >"$WORK/empty.xml"
expect 2 "no <participant" "$BIN/escort-spy" --profile "$WORK/empty.xml" list --seconds 0.1
expect 2 "out of range" "$BIN/escort-spy" --domain 999 robots
echo "ok"
