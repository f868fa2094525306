#!/bin/sh
# Makes the DDS-Security files of an aar simulator network in DIR (docs/reliability.md,
# "DDS-Security"): a test certificate authority, one identity per program kind (host, node, ig,
# operator: a certificate, its private key and its signed permissions), and the signed governance
# of the domain. Every file is what node.security.directory names:
#
#   identity_ca.pem, permissions_ca.pem   the CA's certificate (one CA signs both here)
#   governance.p7s                        every aar topic encrypted, access controlled, no
#                                         unauthenticated participant on any domain
#   <identity>_cert.pem, <identity>_key.pem, <identity>_permissions.p7s
#   ca_key.pem                            the CA's private key: keep it off the simulator machines
#
# Permissions (default DENY for everything not listed):
#   host      publishes aar/AircraftState, aar/FrameTick (and aar_bench/Ping); reads the outputs
#   node      publishes aar/HoseState, aar/HoseModel, aar/CouplingEvent, aar/NodeHealth(2) (and
#             aar_bench/Pong); reads aar/AircraftState, aar/FrameTick, aar/SimControl
#   ig        reads every aar topic, publishes nothing (also the recorder's identity)
#   operator  publishes aar/SimControl; reads aar/NodeHealth(2) and aar/HoseState
#
# The keys are elliptic-curve P-256 (ECDSA with SHA-256, which the PKI-DH plugin of Fast DDS
# 2.9 takes); certificates and permissions are valid for DAYS days (default 3650) from now.
# The CA is a test CA: a real network uses certificates of the organisation's own CA (see
# docs/reliability.md for the steps). Needs openssl. Exit code 0 ok, 2 bad usage, 1 a failed
# openssl step.
#
# usage: tools/make_security.sh DIR [DAYS]
set -eu

if [ $# -lt 1 ] || [ $# -gt 2 ]; then
  echo "usage: $0 DIR [DAYS]" >&2
  exit 2
fi
dir=$1
days=${2:-3650}
case $days in
  '' | *[!0-9]*) echo "$0: DAYS = '$days': must be a whole number of days" >&2; exit 2 ;;
esac
if [ "$days" -lt 1 ] || [ "$days" -gt 36500 ]; then
  echo "$0: DAYS = $days: must be in 1..36500" >&2
  exit 2
fi
command -v openssl > /dev/null || { echo "$0: openssl not found" >&2; exit 1; }
mkdir -p "$dir"
cd "$dir"
umask 077

subject_base="/C=SE/O=aar simulator network"
# the grants name the subjects as RFC 2253 strings, most specific first
grant_subject() { echo "CN=aar $1,O=aar simulator network,C=SE"; }
not_before=$(date -u +%Y-%m-%dT%H:%M:%S)
not_after=$(date -u -d "+$days days" +%Y-%m-%dT%H:%M:%S)

# the certificate authority (digitalSignature: it signs the governance and permissions as S/MIME)
openssl ecparam -name prime256v1 -genkey -noout -out ca_key.pem 2> /dev/null
openssl req -new -x509 -sha256 -key ca_key.pem -days "$days" -subj "$subject_base/CN=aar test CA" \
  -addext "basicConstraints=critical,CA:true" \
  -addext "keyUsage=critical,keyCertSign,cRLSign,digitalSignature" \
  -out identity_ca.pem
cp identity_ca.pem permissions_ca.pem
serial=1000

# one identity: key, certificate signed by the CA
identity() {
  serial=$((serial + 1))
  openssl ecparam -name prime256v1 -genkey -noout -out "$1_key.pem" 2> /dev/null
  openssl req -new -sha256 -key "$1_key.pem" -subj "$subject_base/CN=aar $1" -out "$1.csr"
  printf 'basicConstraints=CA:false\nkeyUsage=critical,digitalSignature,keyAgreement\n' > "$1.ext"
  openssl x509 -req -sha256 -in "$1.csr" -CA identity_ca.pem -CAkey ca_key.pem \
    -set_serial "$serial" -days "$days" -extfile "$1.ext" -out "$1_cert.pem" 2> /dev/null
  rm -f "$1.csr" "$1.ext"
}

topics() {
  for t in "$@"; do printf '            <topic>%s</topic>\n' "$t"; done
}

# the permissions of identity $1: publish list $2, subscribe list $3 (space-separated)
permissions() {
  # shellcheck disable=SC2086
  {
    cat << XML
<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_permissions.xsd">
  <permissions>
    <grant name="aar_$1">
      <subject_name>$(grant_subject "$1")</subject_name>
      <validity>
        <not_before>$not_before</not_before>
        <not_after>$not_after</not_after>
      </validity>
      <allow_rule>
        <domains><id_range><min>0</min><max>232</max></id_range></domains>
XML
    if [ -n "$2" ]; then
      printf '        <publish>\n          <topics>\n'
      topics $2
      printf '          </topics>\n        </publish>\n'
    fi
    if [ -n "$3" ]; then
      printf '        <subscribe>\n          <topics>\n'
      topics $3
      printf '          </topics>\n        </subscribe>\n'
    fi
    cat << XML
      </allow_rule>
      <default>DENY</default>
    </grant>
  </permissions>
</dds>
XML
  } > "$1_permissions.xml"
  openssl smime -sign -in "$1_permissions.xml" -text -out "$1_permissions.p7s" \
    -signer permissions_ca.pem -inkey ca_key.pem
  rm -f "$1_permissions.xml"
}

outputs="aar/HoseState aar/HoseModel aar/CouplingEvent aar/NodeHealth aar/NodeHealth2"
for who in host node ig operator; do identity "$who"; done
permissions host "aar/AircraftState aar/FrameTick aar_bench/Ping" "$outputs aar_bench/Pong"
permissions node "$outputs aar_bench/Pong" "aar/AircraftState aar/FrameTick aar/SimControl aar_bench/Ping"
permissions ig "" "$outputs aar/AircraftState aar/FrameTick aar/SimControl"
permissions operator "aar/SimControl" "aar/NodeHealth aar/NodeHealth2 aar/HoseState"

# the governance: every topic of every domain protected
cat > governance.xml << XML
<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_governance.xsd">
  <domain_access_rules>
    <domain_rule>
      <domains><id_range><min>0</min><max>232</max></id_range></domains>
      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>
      <enable_join_access_control>true</enable_join_access_control>
      <discovery_protection_kind>ENCRYPT</discovery_protection_kind>
      <liveliness_protection_kind>ENCRYPT</liveliness_protection_kind>
      <rtps_protection_kind>NONE</rtps_protection_kind>
      <topic_access_rules>
        <topic_rule>
          <topic_expression>*</topic_expression>
          <enable_discovery_protection>true</enable_discovery_protection>
          <enable_liveliness_protection>true</enable_liveliness_protection>
          <enable_read_access_control>true</enable_read_access_control>
          <enable_write_access_control>true</enable_write_access_control>
          <metadata_protection_kind>ENCRYPT</metadata_protection_kind>
          <data_protection_kind>ENCRYPT</data_protection_kind>
        </topic_rule>
      </topic_access_rules>
    </domain_rule>
  </domain_access_rules>
</dds>
XML
openssl smime -sign -in governance.xml -text -out governance.p7s -signer permissions_ca.pem \
  -inkey ca_key.pem
rm -f governance.xml
chmod 644 ./*.pem ./*.p7s
chmod 600 ./*_key.pem
echo "$0: test CA, identities host node ig operator, governance in $dir" >&2
