#!/bin/sh
# replay_long.sh BUILD_DIR [HOURS...]: peak memory and wall time of
# `borenav replay` on long 400 Hz logs (default 1 h and 10 h), made on the fly
# by tests/tools/gen_ln200 in a temporary directory that is removed after.
# Peak memory is /usr/bin/time -v's "Maximum resident set size".
# Output: one row per run, one row per second written (--output-rate 1).
set -eu
build=${1:?usage: replay_long.sh BUILD_DIR [HOURS...]}
shift
[ $# -gt 0 ] || set -- 1 10
gen=$build/tests/gen_ln200
cli=$build/cli/borenav
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
for h in "$@"; do
  secs=$((h * 3600))
  # the sample's 900 s of turns, repeated to cover the log after the 600 s rest
  rep=$(( (secs + 899) / 900 ))
  "$gen" --rate 400 --duration "$secs" --repeat "$rep" -o "$tmp/log.txt"
  size=$(du -m "$tmp/log.txt" | cut -f1)
  /usr/bin/time -v "$cli" replay "$tmp/log.txt" --rate 400 --lat 51.0794278 \
      --lon -114.132858 --height 1106.6 --attitude 2,-1.5,30 --hold-height \
      --output-rate 1 -o "$tmp/out.csv" 2> "$tmp/time.txt"
  rss=$(sed -n 's/.*Maximum resident set size (kbytes): //p' "$tmp/time.txt")
  wall=$(sed -n 's/.*Elapsed (wall clock) time (h:mm:ss or m:ss): //p' "$tmp/time.txt")
  user=$(sed -n 's/.*User time (seconds): //p' "$tmp/time.txt")
  rows=$(($(wc -l < "$tmp/out.csv") - 1))
  echo "replay of ${h} h at 400 Hz ($((secs * 400)) samples, ${size} MB log): max RSS ${rss} kB, wall ${wall}, user ${user} s, ${rows} rows"
  rm -f "$tmp/log.txt" "$tmp/out.csv"
done
