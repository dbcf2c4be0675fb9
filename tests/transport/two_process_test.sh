#!/usr/bin/env bash
# Two processes exchange TrackedHumans (20 humans, 100 Hz) and LaserScan (720 beams, 40 Hz)
# for 3 s over reliable QoS: the subscriber must receive every sample, in order, with the exact
# contents (it exits non-zero otherwise). Usage: two_process_test.sh BIN_DIR DOMAIN [PROFILE_ARGS]
set -euo pipefail
bin=$1
# The domain run_on_free_dds_domain.sh chose, if it ran us; else the one given.
domain=${COOPNAV_TEST_DOMAIN_ID:-$2}
shift 2
"$bin/coopnav_dds_sub" --domain "$domain" --reliable --expect-tracks 300 --expect-scans 120 \
  --timeout 30 "$@" &
sub=$!
"$bin/coopnav_dds_pub" --domain "$domain" --reliable --duration 3 --wait-subscribers 1 \
  --wait-timeout 20 "$@"
wait "$sub"
