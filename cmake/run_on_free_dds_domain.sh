#!/bin/sh
# run_on_free_dds_domain.sh DOMAIN COMMAND [ARGS...]
#
# Runs a DDS test on a domain id that no other coopnav test on this host is using at the moment.
# Within one build tree every DDS test has a domain of its own (cmake/CoopnavTesting.cmake), but
# two build trees (two checkouts, a CI job next to a developer) number their tests alike, and
# their daemons and harnesses then discover each other: a test read another tree's daemon's
# commands ("moving after the fault"). So each run takes an exclusive lock on its domain in
# /tmp; if another tree holds it, the next candidate DOMAIN + 50, + 100, ... (up to 232) is
# tried, and only when all are taken does it wait for the first. The lock is an open file
# descriptor inherited by the test and its children (coopnavd), released when they exit.
set -eu
base="$1"
shift
lock_dir="${TMPDIR:-/tmp}"
d="$base"
while [ "$d" -le 232 ]; do
  exec 9>"$lock_dir/coopnav-dds-domain-$d.lock"
  if flock -n 9; then
    COOPNAV_TEST_DOMAIN_ID="$d" exec "$@"
  fi
  exec 9>&-
  d=$((d + 50))
done
exec 9>"$lock_dir/coopnav-dds-domain-$base.lock"
echo "run_on_free_dds_domain: every candidate domain for $base is in use; waiting for $base" >&2
flock 9
COOPNAV_TEST_DOMAIN_ID="$base" exec "$@"
