#!/usr/bin/env bash
# escort-spy through a discovery server: the mission's processes are clients (ROS_DISCOVERY_SERVER);
# a spy without a profile sees none of them, the spy with --profile config/spy_super_client.xml (a
# SUPER_CLIENT of the same server) lists every participant with its pid and every topic.
source "$(dirname "$0")/mission.sh"
port=$((11811 + ESCORT_DOMAIN))
sed "s|<port>11811</port>|<port>$port</port>|" "$ESCORT_SOURCE_DIR/config/spy_super_client.xml" >"$WORK/super.xml"
start server fast-discovery-server -i 0 -l 127.0.0.1 -p "$port"
ROS_DISCOVERY_SERVER="127.0.0.1:$port" mission 1
ROS_DISCOVERY_SERVER="127.0.0.1:$port" "$BIN/escort-spy" wait 20 --timeout 60 >/dev/null || fail "no tick 20"
"$BIN/escort-spy" list --json --seconds 3 >"$WORK/plain.json" || fail "list failed"
grep -q '"escort-world"' "$WORK/plain.json" && fail "a plain spy discovered the server's clients: $(cat "$WORK/plain.json")"
"$BIN/escort-spy" --profile "$WORK/super.xml" list --json --seconds 3 >"$WORK/super.json" || fail "list --profile failed"
for pid in "$WORLD" "$CONVOY" "${SCOUT[1]}"; do
  grep -q "\"pid\": $pid," "$WORK/super.json" || fail "the super client did not list pid $pid: $(cat "$WORK/super.json")"
done
for t in clock terrain intruders pose report team plan params status mission belief belief_record; do
  grep -q "\"topic\": \"escort/$t\"" "$WORK/super.json" || fail "the super client did not list escort/$t: $(cat "$WORK/super.json")"
done
echo "ok"
