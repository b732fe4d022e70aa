#!/usr/bin/env bash
# make demo: a default mission on this machine.
set -euo pipefail
build=${1:-build}
bin="$build/bin"
out="$build/demo"
mkdir -p "$out"
if [[ -x $bin/escort-launch ]]; then
  "$bin/escort-launch" --scouts 8 --report "$out/report.json" --picture "$out/mission.png"
  echo "report:  $out/report.json"
  echo "picture: $out/mission.png"
else
  # The distributed runtime (escort-launch) is not built yet: show the terrain of the default mission.
  "$bin/escort-map" generate --seed 1 -o "$out/map.png"
  "$bin/escort-map" info "$out/map.png"
  "$bin/escort-map" render "$out/map.png" -o "$out/map_view.png"
  echo "picture: $out/map_view.png"
fi
