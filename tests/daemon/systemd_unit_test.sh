#!/usr/bin/env bash
# The shipped unit passes `systemd-analyze verify` (with its paths pointed at the build tree)
# and its offline security exposure stays low. Usage: systemd_unit_test.sh SOURCE_DIR BIN_DIR
set -euo pipefail
src=$1
bin=$2
if ! command -v systemd-analyze >/dev/null; then
  echo "systemd-analyze not installed" >&2
  exit 1
fi
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
sed "s#/usr/bin/coopnavd#$bin/coopnavd#g; s#/etc/coopnav/#$src/config/#g" \
  "$src/systemd/coopnavd.service" > "$tmp/coopnavd.service"
systemd-analyze verify "$tmp/coopnavd.service"
exposure=$(systemd-analyze security --offline=true "$tmp/coopnavd.service" 2>/dev/null |
  sed -n 's/.*Overall exposure level for coopnavd.service: \([0-9.]*\).*/\1/p')
echo "exposure: $exposure"
awk -v e="$exposure" 'BEGIN { exit !(e != "" && e <= 2.5) }'
