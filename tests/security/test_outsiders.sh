#!/usr/bin/env bash
# test_security_outsiders (issue 17). Beside a secure lockstep mission, on its domain, from before
# it starts to its end:
#   nocert    an outsider without security
#   otherca   an outsider with a complete key set of another mission's CA
#   denied    a mission certificate whose (mission-signed) permissions deny every escort topic; its
#             own governance does not enforce them (it stands in for a modified middleware), so the
#             mission's access control must
#   scout     scout-1's own identity and the mission's governance: it tries to write escort/plan and
#             escort/clock (its access control refuses) and a hello of scout 2 (the receivers refuse:
#             not scout-2's certificate)
# each reading every mission topic and forging params, plans, clocks and poses. None receives a
# sample or matches a mission reader, the report is escort-sim's (but for the counted forged
# hellos), and the world logs each refused participant once. Then the nocert outsider against the
# same mission without security: it reads the mission and the convoy takes its forged weights.
source "$(dirname "$0")/../integration/lib.sh"
K=$WORK/keys
MISSION=(--scouts 3 --seed 2)
PKI=${ESCORT_SOURCE_DIR:?}/scripts/escort-pki
"$PKI" init "$K" --scouts 3 >"$WORK/pki.log" && "$PKI" init "$WORK/other" --scouts 1 >>"$WORK/pki.log" ||
  fail "escort-pki: $(cat "$WORK/pki.log")"

# The denied outsider: a mission certificate (CN=intruder), permissions that allow no escort topic,
# and a governance without read/write access control, all signed by the mission's CAs.
d=$K/intruder
mkdir -p "$d"
openssl genpkey -algorithm EC -pkeyopt ec_paramgen_curve:P-256 -out "$d/key.pem" 2>/dev/null
openssl req -new -key "$d/key.pem" -sha256 -subj "/O=escort/CN=intruder" -out "$d/cert.csr"
openssl x509 -req -in "$d/cert.csr" -CA "$K/identity_ca.pem" -CAkey "$K/ca/identity_ca.key" -CAserial "$K/ca/identity_ca.srl" \
  -days 2 -sha256 -out "$d/cert.pem" 2>/dev/null
sed -e 's/monitor/intruder/g' -e 's#escort/\*#nothing/*#' "$K/monitor/permissions.xml" >"$d/permissions.xml"
sign() { openssl smime -sign -in "$1" -text -out "$2" -signer "$K/permissions_ca.pem" -inkey "$K/ca/permissions_ca.key"; }
sign "$d/permissions.xml" "$d/permissions.p7s"
sed -E 's#<enable_(read|write)_access_control>true#<enable_\1_access_control>false#' "$K/governance.xml" >"$WORK/lax.xml"
sign "$WORK/lax.xml" "$WORK/lax.p7s"

"$BIN/escort-sim" -q "${MISSION[@]}" --report "$WORK/sim.json" >/dev/null || fail "escort-sim"

outsider() {  # outsider NAME ARGS...: an outsider that forges params, plans and a scout's hello
  start "$1" "$BIN/escort-outsider" --seconds 600 --out "$WORK/$1.json" --write escort/params --write escort/plan \
    --write escort/pose "${@:2}"
}
finish() {  # finish NAME...: stops the outsiders, waits for their JSON
  local i
  for i in "${!PIDS[@]}"; do kill -TERM "${PIDS[$i]}" 2>/dev/null || true; done
  for n in "$@"; do wait_for 20 test -s "$WORK/$n.json" || fail "outsider $n wrote nothing: $(cat "$WORK/$n.log")"; done
}
field() { python3 -c "import json,sys; j=json.load(open(sys.argv[1])); print(eval(sys.argv[2]))" "$@"; }

outsider nocert
outsider otherca --security "$WORK/other" --identity scout-1
outsider denied --security "$K" --identity intruder --governance "$WORK/lax.p7s"
outsider scout --security "$K" --identity scout-1 --write escort/clock
sleep 3
secure_launch "$WORK/secure.json" "$WORK/logs" "$WORK/launch.log" "${MISSION[@]}" --security "$K" ||
  fail "the secure mission failed: $(tail -n 20 "$WORK/launch.log")"
finish nocert otherca denied scout
for n in nocert otherca denied scout; do echo "$n: $(cat "$WORK/$n.json")"; done
for n in nocert otherca denied; do  # (scout-1's identity may read, and its pose writer match: it is a scout)
  [[ $(field "$WORK/$n.json" 'j["received_total"]') == 0 ]] || fail "outsider $n received mission samples"
  [[ $(field "$WORK/$n.json" 'sum(j["matched_readers"].values())') == 0 ]] || fail "a mission reader matched outsider $n"
done
[[ $(field "$WORK/scout.json" 'j["writers"]["escort/plan"] + j["writers"]["escort/clock"]') == refusedrefused ]] ||
  fail "scout-1's identity could write escort/plan or escort/clock"
[[ $(field "$WORK/scout.json" 'j["writers"]["escort/pose"]') == created ]] || fail "scout-1's identity could not write its pose"

# The report is escort-sim's; only the forged hellos of scout 2 from scout-1's identity are counted.
python3 - "$WORK/sim.json" "$WORK/secure.json" <<'EOF' || fail "the secure mission's report is not escort-sim's"
import json, sys
sim, sec = (json.load(open(f)) for f in sys.argv[1:])
rejected = sec.pop("rejected", {})
sim.pop("rejected", None)
diff = {k: (sim.get(k), sec.get(k)) for k in sim.keys() | sec.keys() if sim.get(k) != sec.get(k)}
assert not diff, f"the reports differ: {diff}"
assert rejected.get("escort/pose", {}).get("wrong_writer", 0) > 0, f"no forged hello rejected: {rejected}"
print("secure mission: escort-sim's report; rejected", rejected)
EOF

# Once per offender: the outsiders that fail authentication (nocert, otherca) are named once in the
# world's and the convoy's logs; access control's refusals of the denied outsider's endpoints
# (Fast DDS names only the local endpoint) once per local endpoint, not per announcement.
for p in world convoy; do
  grep "security: refused" "$WORK/logs/escort-$p.log" >"$WORK/refused-$p.txt" || true
  echo "escort-$p:" && cat "$WORK/refused-$p.txt"
  # A robot that took a stuck handshake for stuck joins again with a new participant, which logs anew.
  lives=$(($(grep -c "joining again with a new participant" "$WORK/logs/escort-$p.log" || true) + 1))
  for n in nocert otherca; do
    g=$(field "$WORK/$n.json" 'j["guid"]')
    [[ $(grep -c "participant $g" "$WORK/refused-$p.txt") == "$lives" ]] ||
      fail "escort-$p did not log outsider $n ($g) once per participant ($lives)"
  done
  grep "security: access control refused" "$WORK/logs/escort-$p.log" >"$WORK/denied-$p.txt" || true
  cat "$WORK/denied-$p.txt"
  [[ -s $WORK/denied-$p.txt ]] || fail "escort-$p logged no access-control refusal"
  [[ -z $(sort "$WORK/denied-$p.txt" | uniq -d) ]] || fail "escort-$p logged a refusal twice"
  grep -q "Security manager returns an error" "$WORK/logs/escort-$p.log" && fail "escort-$p let Fast DDS repeat its refusals"
done

# Without security the same nocert outsider gets in.
PIDS=()
export ESCORT_DOMAIN=$((ESCORT_DOMAIN + 1))
start plain "$BIN/escort-outsider" --seconds 600 --out "$WORK/plain.json" --write escort/params
sleep 3
timeout -k 10 300 "$BIN/escort-launch" "${MISSION[@]}" --report "$WORK/plain-report.json" --logs "$WORK/plainlogs" \
  >"$WORK/plain-launch.log" 2>&1 || true
finish plain
echo "plain: $(cat "$WORK/plain.json")"
(($(field "$WORK/plain.json" 'j["received_total"]') > 0)) || fail "without security the outsider received nothing"
(($(field "$WORK/plain.json" 'j["matched_readers"]["escort/params"]') > 0)) || fail "without security no convoy took weights"
echo "without security: the outsider read $(field "$WORK/plain.json" 'j["received_total"]') samples; digest" \
  "$(grep -o '"trajectory_digest": "[0-9a-f]*"' "$WORK/plain-report.json" || echo none) vs escort-sim's" \
  "$(grep -o '"trajectory_digest": "[0-9a-f]*"' "$WORK/sim.json")"
echo "ok"
