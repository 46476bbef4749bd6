#!/bin/sh
# DDS-Security set-up of the bench (bench.dds.security: on): a bench CA, one key and certificate
# per participant, and the governance and permissions documents signed by the CA (S/MIME), all
# into OUT (the build folder: keys are made per build, never committed). Also, for the tests, a
# second CA ("rogue", which the bench does not trust) with a certificate of its own and its own
# signed documents. Run by the build (target hgv_security_keys); idempotent: an existing CA is
# kept, so the keys of a build stay the same between builds; the documents are signed again.
#   make_security.sh OUT CONFIG_DIR NAME...
# CONFIG_DIR (config/security) holds governance.xml, permissions.xml and participant_security.xml
# (the per-participant profile template, copied next to the keys).
set -eu
out=$1 config=$2
shift 2
governance=$config/governance.xml permissions=$config/permissions.xml
umask 077
mkdir -p "$out"

# ECDSA P-256 with SHA-256: what builtin.PKI-DH signs with (ECDSA-SHA256), and the cheapest
# handshake of the two it supports.
make_ca() {  # dir, subject
  [ -f "$1/ca.pem" ] && return 0
  mkdir -p "$1"
  openssl ecparam -name prime256v1 -genkey -noout -out "$1/ca.key"
  openssl req -x509 -new -key "$1/ca.key" -sha256 -days 3650 -subj "$2" \
    -addext basicConstraints=critical,CA:TRUE -addext keyUsage=critical,digitalSignature,keyCertSign,cRLSign \
    -out "$1/ca.pem"
}

make_cert() {  # ca dir, name
  [ -f "$1/$2.pem" ] && return 0
  openssl ecparam -name prime256v1 -genkey -noout -out "$1/$2.key"
  openssl req -new -key "$1/$2.key" -sha256 -subj "/C=DE/O=HGV bench/CN=$2" -out "$1/$2.csr"
  openssl x509 -req -in "$1/$2.csr" -CA "$1/ca.pem" -CAkey "$1/ca.key" -CAcreateserial \
    -sha256 -days 3650 -out "$1/$2.pem" 2>/dev/null
  rm -f "$1/$2.csr"
}

sign() {  # ca dir, document, signed output
  openssl smime -sign -text -in "$2" -out "$3" -signer "$1/ca.pem" -inkey "$1/ca.key"
}

make_ca "$out" "/C=DE/O=HGV bench/CN=HGV bench CA"
for name in "$@"; do make_cert "$out" "$name"; done
sign "$out" "$governance" "$out/governance.p7s"
sign "$out" "$permissions" "$out/permissions.p7s"

# The rogue CA: same subjects, another key. Its participants present certificates and documents
# that are valid in themselves but signed by a CA the bench does not know; its permissions grant
# its subjects every topic.
make_ca "$out/rogue" "/C=DE/O=HGV bench/CN=HGV bench CA"
make_cert "$out/rogue" controller
make_cert "$out/rogue" launcher
cat > "$out/rogue/permissions.xml" <<PERMISSIONS
<?xml version="1.0" encoding="UTF-8"?>
<dds><permissions>
$(for name in controller launcher; do cat <<GRANT
  <grant name="$name">
    <subject_name>CN=$name,O=HGV bench,C=DE</subject_name>
    <validity><not_before>2024-01-01T00:00:00</not_before><not_after>2099-12-31T23:59:59</not_after></validity>
    <allow_rule>
      <domains><id_range><min>0</min><max>232</max></id_range></domains>
      <publish><topics><topic>*</topic></topics></publish>
      <subscribe><topics><topic>*</topic></topics></subscribe>
    </allow_rule>
    <default>DENY</default>
  </grant>
GRANT
done)
</permissions></dds>
PERMISSIONS
sign "$out/rogue" "$governance" "$out/rogue/governance.p7s"
sign "$out/rogue" "$out/rogue/permissions.xml" "$out/rogue/permissions.p7s"
cp "$config/participant_security.xml" "$out/participant_security.xml"
cp "$config/participant_security.xml" "$out/rogue/participant_security.xml"
chmod 644 "$out"/*.pem "$out"/*.p7s "$out"/rogue/*.pem "$out"/rogue/*.p7s
