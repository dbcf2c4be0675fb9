#!/usr/bin/env bash
# docs/parameters.md is what coopnav_config_doc generates from the shipped configuration now.
# Usage: parameters_doc_test.sh SOURCE_DIR BIN_DIR
set -euo pipefail
src=$1
bin=$2
tmp=$(mktemp)
trap 'rm -f "$tmp"' EXIT
"$bin/coopnav_config_doc" --config "$src/config/coopnavd.yaml" --robots "$src/config/robots" -o "$tmp"
if ! diff -u "$src/docs/parameters.md" "$tmp"; then
  echo "docs/parameters.md is stale (the diff above is committed -> generated)." >&2
  echo "Refresh it with: cmake --build build --target parameters_doc   (then commit it)" >&2
  exit 1
fi
# The reference covers every key of the shipped file: a sample of keys from each section.
for key in '`domain_id`' '`namespace`' '`rate_hz`' '`odom_timeout_s`' '`output_rate_hz`' \
           '`inscribed_radius_m`' '`effort_ratio`' '`threshold_s`' '`limits.max_forward_mps`'; do
  grep -qF "$key" "$tmp" || { echo "generated reference lacks $key" >&2; exit 1; }
done
