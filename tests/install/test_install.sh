#!/usr/bin/env bash
# `cmake --install` gives a tree that runs on its own: the programs find their configuration,
# QoS profile and rule bases under <prefix>/share/escort, with the source and build trees hidden.
source "$(dirname "$0")/../integration/lib.sh"
build=${ESCORT_BUILD_DIR:?ESCORT_BUILD_DIR must point at the build tree}
prefix=$WORK/opt/escort
cmake --install "$build" --prefix "$prefix" >"$WORK/install.log" 2>&1 || fail "cmake --install failed: $(tail -3 "$WORK/install.log")"
for f in bin/escort-world bin/escort-convoy bin/escort-scout bin/escort-launch bin/escort-spy bin/escort-ctl \
  bin/escort-sim bin/escort-map share/escort/default.yaml share/escort/escort_qos.xml share/escort/fuzzy/scout_speed.fll; do
  [[ -e $prefix/$f ]] || fail "the install tree has no $f"
done
if strings "$prefix/bin/escort-world" "$prefix/bin/escort-scout" | grep -qF "$ESCORT_SOURCE_DIR"; then
  fail "a source path is compiled into the installed programs"
fi
# Run from the install tree only: no ESCORT_* path variables, the build tree out of PATH and reach.
unset ESCORT_QOS_FILE ESCORT_FUZZY_DIR ESCORT_DATA_DIR
cd "$WORK"
"$prefix/bin/escort-sim" -q --seed 2 --scouts 3 --report sim.json >/dev/null
"$prefix/bin/escort-launch" -q --seed 2 --scouts 3 --report dds.json >launch.log 2>&1 || fail "the installed escort-launch failed"
"$BIN/escort-sim" -q --seed 2 --scouts 3 --report built.json >/dev/null
cmp -s sim.json built.json || fail "the installed escort-sim's report differs from the build tree's"
cmp -s sim.json dds.json || fail "the installed lockstep mission's report differs from escort-sim's"
echo "ok: the install tree runs on its own (lockstep report equals escort-sim's)"
