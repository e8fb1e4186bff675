#!/bin/bash
# Makes grindid's DDS-Security folder with openssl: a CA, one identity certificate per service
# role, the signed governance and each role's signed permissions.
#
# usage: deploy/security/setup.sh DIR [ROLE...]
#   ROLE: acquisition estimator advisor logger monitor (default: all five)
#   GRINDID_CA_NAME   CA common name (default "grindid CA")
#   GRINDID_CERT_DAYS validity of the certificates in days (default 3650)
#
# Writes:
#   DIR/ca/ca.key, ca.pem         the CA; keep ca.key OFF the plant machines (it signs identities)
#   DIR/governance.xml            authentication required; RTPS, discovery, liveliness and data
#                                 encrypted and authenticated (AES-GCM-GMAC); read/write access control
#   DIR/<role>/                   what one machine needs for that role, self-contained:
#     ca.pem governance.p7s cert.pem key.pem permissions.xml permissions.p7s
# Running it again on the same DIR keeps the CA and re-issues the roles' files.
# Permissions (default DENY otherwise), on every domain 0..232:
#   acquisition  publishes contact_samples, source_status, sim_truth
#   estimator    subscribes contact_samples, source_status; publishes estimates, estimator_status
#   advisor      subscribes contact_samples, estimates, estimator_status, source_status;
#                publishes contact_model, advisories
#   logger       subscribes every grindid topic, publishes nothing
#   monitor      subscribes contact_samples (best effort: to see a source fall silent),
#                estimates, estimator_status, source_status, advisories; publishes nothing
set -euo pipefail

if [ $# -lt 1 ] || [ "$1" = "-h" ] || [ "$1" = "--help" ]; then
  # The comment block at the top, up to the first line of code.
  awk 'NR > 1 && !/^#/ { exit } NR > 1 { sub(/^# ?/, ""); print }' "$0"
  [ $# -ge 1 ] && exit 0 || exit 2
fi
command -v openssl >/dev/null || { echo "setup.sh: openssl not found (apt-get install openssl)" >&2; exit 1; }

dir=$1
shift
roles=("$@")
[ ${#roles[@]} -gt 0 ] || roles=(acquisition estimator advisor logger monitor)
days=${GRINDID_CERT_DAYS:-3650}
ca_name=${GRINDID_CA_NAME:-grindid CA}

topic() { printf 'rt/grindid/%s' "$1"; }
publishes() {
  case $1 in
    acquisition) echo "contact_samples source_status sim_truth" ;;
    estimator) echo "estimates estimator_status" ;;
    advisor) echo "contact_model advisories" ;;
    logger | monitor) echo "" ;;
    *) echo "setup.sh: unknown role '$1' (expected acquisition, estimator, advisor, logger, monitor)" >&2; exit 2 ;;
  esac
}
subscribes() {
  case $1 in
    acquisition) echo "" ;;
    estimator) echo "contact_samples source_status" ;;
    advisor) echo "contact_samples estimates estimator_status source_status" ;;
    logger) echo "contact_samples estimates estimator_status source_status sim_truth contact_model advisories" ;;
    monitor) echo "contact_samples estimates estimator_status source_status advisories" ;;
  esac
}
for role in "${roles[@]}"; do publishes "$role" >/dev/null; done

mkdir -p "$dir/ca"
chmod 700 "$dir/ca"
ca_key=$dir/ca/ca.key ca_pem=$dir/ca/ca.pem
if [ ! -f "$ca_key" ]; then
  openssl ecparam -name prime256v1 -genkey -noout -out "$ca_key" 2>/dev/null
  chmod 600 "$ca_key"
  openssl req -x509 -new -key "$ca_key" -sha256 -days "$days" -subj "/O=grindid/CN=$ca_name" \
    -out "$ca_pem"
  echo "CA created: $ca_pem"
else
  echo "CA kept: $ca_pem"
fi

sign() {  # sign IN OUT: S/MIME signature by the CA (what DDS-Security reads)
  openssl smime -sign -in "$1" -text -out "$2" -signer "$ca_pem" -inkey "$ca_key"
}

cat >"$dir/governance.xml" <<'XML'
<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-Security/20170801/omg_shared_ca_governance.xsd">
  <domain_access_rules>
    <domain_rule>
      <domains><id_range><min>0</min><max>232</max></id_range></domains>
      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>
      <enable_join_access_control>true</enable_join_access_control>
      <discovery_protection_kind>ENCRYPT</discovery_protection_kind>
      <liveliness_protection_kind>ENCRYPT</liveliness_protection_kind>
      <!-- Every submessage is protected on its own (metadata_protection_kind below: AES-GCM
           over each DATA, HEARTBEAT, ACKNACK, ..., payloads encrypted again), and discovery and
           liveliness are encrypted. Whole-message protection stays off: Fast DDS 2.9 packs
           submessages into a message without leaving room for the RTPS-level encryption's
           prefix and postfix, and the Debian build (statistics on) then aborts the sending
           process on an assertion in add_statistics_submessage. It did in 4 of 11 runs of the
           secure pipeline test; with this setting in 0 of 8. What whole-message protection
           would add, the RTPS header and INFO_TS/INFO_DST, grindid does not rely on: sample
           times travel inside the protected payload. -->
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
sign "$dir/governance.xml" "$dir/governance.p7s"

topics_xml() {
  local name
  for name in $1; do printf '            <topic>%s</topic>\n' "$(topic "$name")"; done
}

# A day back, so a machine whose clock lags a little still accepts the grant.
not_before=$(date -u -d "-1 day" +%Y-%m-%dT%H:%M:%S)
not_after=$(date -u -d "+$days days" +%Y-%m-%dT%H:%M:%S)
for role in "${roles[@]}"; do
  out=$dir/$role
  mkdir -p "$out"
  openssl ecparam -name prime256v1 -genkey -noout -out "$out/key.pem" 2>/dev/null
  chmod 600 "$out/key.pem"
  openssl req -new -key "$out/key.pem" -subj "/O=grindid/CN=grindid-$role" -out "$out/cert.csr"
  openssl x509 -req -in "$out/cert.csr" -CA "$ca_pem" -CAkey "$ca_key" -CAcreateserial \
    -CAserial "$dir/ca/ca.srl" -sha256 -days "$days" -out "$out/cert.pem" 2>/dev/null
  rm -f "$out/cert.csr"
  # The subject exactly as DDS-Security compares it (RFC 2253 order).
  subject=$(openssl x509 -in "$out/cert.pem" -noout -subject -nameopt RFC2253 | sed 's/^subject=//')
  {
    cat <<XML
<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-Security/20170801/omg_shared_ca_permissions.xsd">
  <permissions>
    <grant name="grindid_$role">
      <subject_name>$subject</subject_name>
      <validity>
        <not_before>$not_before</not_before>
        <not_after>$not_after</not_after>
      </validity>
      <allow_rule>
        <domains><id_range><min>0</min><max>232</max></id_range></domains>
XML
    pub=$(publishes "$role") sub=$(subscribes "$role")
    if [ -n "$pub" ]; then
      printf '        <publish>\n          <topics>\n%s\n          </topics>\n        </publish>\n' "$(topics_xml "$pub")"
    fi
    if [ -n "$sub" ]; then
      printf '        <subscribe>\n          <topics>\n%s\n          </topics>\n        </subscribe>\n' "$(topics_xml "$sub")"
    fi
    cat <<XML
      </allow_rule>
      <default>DENY</default>
    </grant>
  </permissions>
</dds>
XML
  } >"$out/permissions.xml"
  sign "$out/permissions.xml" "$out/permissions.p7s"
  cp "$ca_pem" "$out/ca.pem"
  cp "$dir/governance.p7s" "$out/governance.p7s"
  echo "identity $role: $out (subject $subject)"
done
