#!/bin/sh
# ctest recording_mcap_core_crosscheck: installs the third-party MCAP reader (@mcap/core) and
# the ROS 2 CDR decoder (@foxglove/rosmsg, @foxglove/rosmsg2-serialization) from npm into the
# build tree, once (later runs find them there and do not touch the network), writes a file with
# coopnav and runs mcap_core_check.js on it.
# Exit codes: 0 pass, 1 the reader disagrees with our file (FAIL), 77 npm could not install the
# packages, e.g. no network (ctest SKIP_RETURN_CODE).
# Usage: mcap_core_check.sh NODE NPM PREFIX COOPNAV PEDESTRIANS_TXT CHECK_JS
set -u
node=$1 npm=$2 prefix=$3 coopnav=$4 pedestrians=$5 check_js=$6
packages="@mcap/core@2.2.2 @foxglove/rosmsg@5.0.5 @foxglove/rosmsg2-serialization@3.1.0"
modules=$prefix/node_modules
stamp=$prefix/installed-packages.txt

installed=yes
[ "$(cat "$stamp" 2>/dev/null)" = "$packages" ] || installed=no
for dir in @mcap/core @foxglove/rosmsg @foxglove/rosmsg2-serialization; do
  [ -f "$modules/$dir/package.json" ] || installed=no
done
if [ "$installed" = no ]; then
  echo "installing $packages into $prefix (npm, once per build tree)"
  mkdir -p "$prefix" || exit 1
  rm -f "$stamp"
  # A short fetch timeout and one retry: without network this gives up in about a minute.
  # shellcheck disable=SC2086
  if ! timeout 300 "$npm" install --prefix "$prefix" --cache "$prefix/npm-cache" --no-audit \
       --no-fund --no-save --fetch-retries=1 --fetch-timeout=30000 $packages; then
    echo "SKIP: npm could not install $packages (no network or no registry?);" \
         "the third-party reader check did not run" >&2
    exit 77
  fi
  echo "$packages" > "$stamp"
fi

file=$prefix/students003_uncompressed.mcap
# @mcap/core needs a decompression handler for zstd/lz4 chunks: the file is written uncompressed.
"$coopnav" import-crowd "$pedestrians" --compression none --out "$file" 2>/dev/null || {
  echo "coopnav import-crowd failed" >&2
  exit 1
}
# 2161 TrackedHumans: students003's 216 s at 10 Hz, as tests/tools' importer test asserts.
NODE_PATH=$modules "$node" "$check_js" "$file" rt/humans/tracks coopnav_msgs/msg/TrackedHumans 2161
