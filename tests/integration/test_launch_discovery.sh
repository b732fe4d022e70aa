#!/usr/bin/env bash
# escort-launch --discovery server: the launcher starts a fast-discovery-server on loopback, every
# process is its client over UDP, the report equals the one with simple discovery (trajectory
# digest included), and the server is gone when the launcher exits. --discovery auto keeps simple
# discovery for a small team (no server log). A server that fails to start is started again.
source "$(dirname "$0")/lib.sh"
command -v fast-discovery-server >/dev/null || { echo "SKIP: no fast-discovery-server"; exit 77; }
digest() { grep -o '"trajectory_digest": "[0-9a-f]*"' "$1"; }
# The first server start fails as a server does whose port another socket took: the launcher says
# why and starts it again on another port.
real=$(command -v fast-discovery-server)
mkdir -p "$WORK/path"
cat >"$WORK/path/fast-discovery-server" <<EOS
#!/usr/bin/env bash
[[ -e $WORK/failed-once ]] && exec "$real" "\$@"
touch "$WORK/failed-once"
echo "Server creation failed with the given settings (simulated)"
exit 1
EOS
chmod +x "$WORK/path/fast-discovery-server"
PATH="$WORK/path:$PATH" "$BIN/escort-launch" --scouts 3 --seed 4 --discovery server --report "$WORK/server.json" --logs "$WORK/server" \
  >"$WORK/server.log" 2>&1 || fail "--discovery server: exit $? ($(tail -n 5 "$WORK/server.log"))"
pid=$(sed -n 's/^discovery server on 127\.0\.0\.1:[0-9]* (pid \([0-9]*\)), UDP only$/\1/p' "$WORK/server.log")
[[ -n $pid ]] || fail "no discovery server line: $(head -n 3 "$WORK/server.log")"
grep -q "Server is running" "$WORK/server/fast-discovery-server.log" || fail "the server did not run"
grep -q "exited with code 1 (Server creation failed with the given settings (simulated)); trying another port" \
  "$WORK/server.log" || fail "no retry after a failed server start: $(head -n 3 "$WORK/server.log")"
if kill -0 "$pid" 2>/dev/null && grep -q fast-discovery "/proc/$pid/cmdline" 2>/dev/null; then fail "the server (pid $pid) outlived its launcher"; fi
"$BIN/escort-launch" -q --scouts 3 --seed 4 --report "$WORK/simple.json" --logs "$WORK/simple" \
  >"$WORK/simple.log" 2>&1 || fail "--discovery auto: exit $?"
[[ ! -e $WORK/simple/fast-discovery-server.log ]] || fail "--discovery auto started a server for 3 scouts"
[[ -n $(digest "$WORK/server.json") && $(digest "$WORK/server.json") == "$(digest "$WORK/simple.json")" ]] ||
  fail "reports differ: server $(digest "$WORK/server.json"), simple $(digest "$WORK/simple.json")"
echo "same report over the server ($(digest "$WORK/server.json"))"
echo "ok"
