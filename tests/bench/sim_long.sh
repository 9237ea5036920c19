#!/bin/sh
# sim_long.sh BUILD_DIR: wall time and peak memory (/usr/bin/time -v's
# "Maximum resident set size") of `borenav simulate` on the 1 h and 10 h
# rotary-drilling scenarios beside this script, 400 Hz, the log written to
# /dev/null through stdout and the truth at 1 Hz to a temporary file.
set -eu
build=${1:?usage: sim_long.sh BUILD_DIR}
here=$(dirname "$0")
cli=$build/cli/borenav
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
for h in 1h 10h; do
  /usr/bin/time -v "$cli" simulate "$here/sim_long_$h.scn" -o - --truth "$tmp/truth.csv" \
      --truth-rate 1 > /dev/null 2> "$tmp/time.txt"
  rss=$(sed -n 's/.*Maximum resident set size (kbytes): //p' "$tmp/time.txt")
  wall=$(sed -n 's/.*Elapsed (wall clock) time (h:mm:ss or m:ss): //p' "$tmp/time.txt")
  user=$(sed -n 's/.*User time (seconds): //p' "$tmp/time.txt")
  rows=$(($(wc -l < "$tmp/truth.csv") - 1))
  echo "simulate $h at 400 Hz: max RSS ${rss} kB, wall ${wall}, user ${user} s, ${rows} truth rows"
done
