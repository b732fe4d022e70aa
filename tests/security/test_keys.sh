#!/usr/bin/env bash
# test_security_keys (issue 17): escort-pki makes a mission's key material (keys 0600, everything
# signed and verifiable with openssl; a second run keeps the CAs and adds identities), and a program
# given bad key material exits 2 naming the file and the reason, before it joins the domain.
source "$(dirname "$0")/../integration/lib.sh"
PKI=${ESCORT_SOURCE_DIR:?}/scripts/escort-pki
K=$WORK/keys

"$PKI" init "$K" --scouts 2 --days 30 >"$WORK/pki.log" || fail "escort-pki init: $(cat "$WORK/pki.log")"
for id in world convoy operator monitor scout-1 scout-2; do
  for f in cert.pem key.pem permissions.xml permissions.p7s; do [[ -f $K/$id/$f ]] || fail "no $id/$f"; done
  [[ $(stat -c %a "$K/$id/key.pem") == 600 ]] || fail "$id/key.pem is not 0600"
  openssl verify -CAfile "$K/identity_ca.pem" "$K/$id/cert.pem" >/dev/null || fail "$id's certificate does not verify"
  openssl x509 -in "$K/$id/cert.pem" -noout -text | grep -q "ASN1 OID: prime256v1" || fail "$id's key is not P-256"
  openssl smime -verify -in "$K/$id/permissions.p7s" -CAfile "$K/permissions_ca.pem" -out /dev/null 2>/dev/null ||
    fail "$id's permissions are not signed by the permissions CA"
done
[[ $(stat -c %a "$K/ca/identity_ca.key") == 600 && $(stat -c %a "$K/ca/permissions_ca.key") == 600 ]] || fail "CA keys not 0600"
openssl smime -verify -in "$K/governance.p7s" -CAfile "$K/permissions_ca.pem" -out /dev/null 2>/dev/null ||
  fail "the governance is not signed by the permissions CA"
grep -q "<topic>escort/plan</topic>" "$K/scout-1/permissions.xml" && fail "a scout may write escort/plan"
grep -q "<publish>" "$K/monitor/permissions.xml" && fail "the monitor may write"

# A second run keeps the CAs and the existing identities, and adds scout-3.
ca=$(sha256sum <"$K/identity_ca.pem") s1=$(sha256sum <"$K/scout-1/cert.pem")
"$PKI" init "$K" --scouts 3 >>"$WORK/pki.log" || fail "escort-pki init again"
[[ $(sha256sum <"$K/identity_ca.pem") == "$ca" ]] || fail "a second run replaced the mission CA"
[[ $(sha256sum <"$K/scout-1/cert.pem") == "$s1" ]] || fail "a second run replaced scout-1's certificate"
openssl verify -CAfile "$K/identity_ca.pem" "$K/scout-3/cert.pem" >/dev/null || fail "no valid scout-3 after a second run"
"$PKI" init "$K" --scouts x >/dev/null 2>&1 && fail "escort-pki accepted --scouts x"
"$PKI" init "$WORK/other" --scouts 1 >>"$WORK/pki.log" || fail "escort-pki init other"

# expect_bad NAME FILE-PATTERN REASON-PATTERN CMD...: CMD exits 2, its stderr names the file and the reason.
expect_bad() {
  local name=$1 file=$2 reason=$3 rc=0
  shift 3
  timeout 20 "$@" >"$WORK/$name.log" 2>&1 || rc=$?
  ((rc == 2)) || fail "$name: exit $rc, expected 2: $(cat "$WORK/$name.log")"
  grep -q -- "$file" "$WORK/$name.log" || fail "$name: the message does not name $file: $(cat "$WORK/$name.log")"
  grep -qE -- "$reason" "$WORK/$name.log" || fail "$name: the message does not say '$reason': $(cat "$WORK/$name.log")"
  echo "$name: $(head -n 1 "$WORK/$name.log")"
}
bad() { rm -rf "$WORK/bad" && cp -r "$K" "$WORK/bad"; }  # a fresh copy to spoil

expect_bad no_dir "$WORK/none" "not a directory" "$BIN/escort-scout" --id 1 --security "$WORK/none"
bad && rm "$WORK/bad/scout-1/key.pem"
expect_bad no_key "bad/scout-1/key.pem" "missing" "$BIN/escort-scout" --id 1 --security "$WORK/bad"
bad && rm "$WORK/bad/governance.p7s"
ESCORT_SECURITY=$WORK/bad expect_bad env_governance "bad/governance.p7s" "missing" "$BIN/escort-ctl" get
bad && cp "$WORK/other/scout-1/"{cert,key}.pem "$WORK/bad/scout-1/"
expect_bad other_ca "bad/scout-1/cert.pem" "not signed by the mission CA" "$BIN/escort-scout" --id 1 --security "$WORK/bad"
bad && cp "$K/scout-2/key.pem" "$WORK/bad/scout-1/key.pem"
expect_bad wrong_key "bad/scout-1/key.pem" "is not the key of" "$BIN/escort-scout" --id 1 --security "$WORK/bad"
bad && sed -i 's/escort\/report/escort\/plan/' "$WORK/bad/scout-1/permissions.p7s"
expect_bad tampered "bad/scout-1/permissions.p7s" "not signed by the permissions CA" \
  "$BIN/escort-scout" --id 1 --security "$WORK/bad"
bad && cp "$WORK/other/permissions_ca.pem" "$WORK/bad/permissions_ca.pem"
expect_bad other_permissions_ca "bad/governance.p7s" "not signed by the permissions CA" \
  "$BIN/escort-world" --security "$WORK/bad"
bad && echo garbage >"$WORK/bad/convoy/cert.pem"
expect_bad garbage "bad/convoy/cert.pem" "not a PEM certificate" "$BIN/escort-convoy" --security "$WORK/bad"
# An expired certificate of the mission CA (openssl x509 cannot backdate: python3-cryptography can).
bad && python3 - "$WORK/bad" <<'EOF'
import datetime, sys
from cryptography import x509
from cryptography.hazmat.primitives import hashes, serialization
d = sys.argv[1]
ca_key = serialization.load_pem_private_key(open(f"{d}/ca/identity_ca.key", "rb").read(), None)
ca = x509.load_pem_x509_certificate(open(f"{d}/identity_ca.pem", "rb").read())
old = x509.load_pem_x509_certificate(open(f"{d}/scout-1/cert.pem", "rb").read())
key = serialization.load_pem_private_key(open(f"{d}/scout-1/key.pem", "rb").read(), None)
now = datetime.datetime.now(datetime.timezone.utc)
cert = (x509.CertificateBuilder().subject_name(old.subject).issuer_name(ca.subject).public_key(key.public_key())
        .serial_number(x509.random_serial_number()).not_valid_before(now - datetime.timedelta(days=30))
        .not_valid_after(now - datetime.timedelta(days=1)).sign(ca_key, hashes.SHA256()))
open(f"{d}/scout-1/cert.pem", "wb").write(cert.public_bytes(serialization.Encoding.PEM))
EOF
expect_bad expired "bad/scout-1/cert.pem" "certificate has expired" "$BIN/escort-scout" --id 1 --security "$WORK/bad"
if ((EUID != 0)); then  # root reads any file
  bad && chmod 000 "$WORK/bad/world/key.pem"
  expect_bad unreadable "bad/world/key.pem" "unreadable" "$BIN/escort-world" --security "$WORK/bad"
fi
# The spy's identity is the monitor: it may read, and --help names the option.
"$BIN/escort-spy" --help | grep -q -- "--security" || fail "escort-spy --help has no --security"
"$BIN/escort-launch" --help | grep -q -- "--security" || fail "escort-launch --help has no --security"
echo "ok"
