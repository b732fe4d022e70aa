#!/usr/bin/env bash
# make demo: a default mission on this machine: the world, the convoy and 8 scouts as separate
# processes over Fast DDS (escort-launch), then the report and a picture of the finished mission.
set -euo pipefail
build=${1:-build}
out="$build/demo"
mkdir -p "$out"
rc=0
"$build/bin/escort-launch" --scouts 8 --report "$out/report.json" --picture "$out/mission.png" --logs "$out/logs" || rc=$?
echo
echo "== report ($out/report.json)"
cat "$out/report.json"
echo
echo "picture of the finished mission: $out/mission.png"
exit $rc
