#!/usr/bin/env bash
# Every DDS program exports escort's Fast DDS 2.9 lease check (idl/wire/src/pdp_liveliness.cpp),
# so that libfastrtps's lease timers call it instead of the one that asserts on a removed peer
# (PDP.cpp:1140), and the dynamic linker binds libfastrtps's call to it.
set -euo pipefail
BIN=${ESCORT_BIN:?ESCORT_BIN must point at build/bin}
grep -q 'FASTRTPS_VERSION_MINOR 9$' /usr/include/*/fastrtps/config.h 2>/dev/null || { echo "SKIP: not Fast DDS 2.9"; exit 77; }
sym=_ZN8eprosima8fastrtps4rtps3PDP35check_remote_participant_livelinessEPNS1_20ParticipantProxyDataE
for p in escort-world escort-convoy escort-scout escort-launch escort-spy escort-ctl; do
  syms=$(nm -D --defined-only "$BIN/$p")
  grep -q " T $sym$" <<<"$syms" || { echo "FAIL: $p does not export the lease check"; exit 1; }
done
echo "ok"
