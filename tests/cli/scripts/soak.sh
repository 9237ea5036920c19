#!/usr/bin/env bash
# soak.sh: a long simulated 400 Hz run streamed `borenav simulate -o - |
# borenav replay - ...` with the filter and the well case's aids, the
# replay's resident memory sampled from /proc during the run.
#   soak.sh BORENAV TRAJ_ERROR DIR HOURS MAX_H_M END_H_M MAX_RSS_GROWTH_KB
# Checks: both commands exit 0; the output has one row per second, every
# cell finite (no nan/inf); traj_error's bounds against the simulator's
# truth (horizontal error, every sigma finite and positive); the replay's
# VmRSS at the end within MAX_RSS_GROWTH_KB of its value after the first
# 5 % of the run (the start-up allocations: tables, buffers, GeographicLib).
# Leaves DIR/soak.csv (the trajectory) and DIR/soak_rss.txt (t_s, VmRSS kB).
set -euo pipefail
bn=$1 err=$2 dir=$3 hours=$4 max_h=$5 end_h=$6 max_growth=$7
mkdir -p "$dir"
cd "$dir"
rm -f soak.csv soak_truth.csv soak_rss.txt soak.fifo soak_depth.csv
secs=$(awk -v h="$hours" 'BEGIN { printf "%d", h * 3600 }')
# At rest, level, heading 97.675 deg (data/sim/static.scn), 400 Hz log of
# increments through the LN-200 error model (seed 11).
cat > soak.scn <<SCN
lat_deg = 51.0794278
lon_deg = -114.132858
h_m = 1106.6
rate_hz = 400
log_rate_hz = 400
attitude_deg = 0.3, -0.2, 97.675
hold = $secs
SCN
# The depth log of a tool at rest: md constant, one row every 10 s (the
# depth tracking's rate); the replay reads it before the log starts.
awk -v n="$secs" 'BEGIN { print "t_s,md_m"; for (t = 0; t <= n; t += 10) printf "%d,1000.0\n", t }' \
  > soak_depth.csv
mkfifo soak.fifo
t0=$(date +%s)
"$bn" simulate soak.scn --imu ln200 --seed 11 -o - --truth soak_truth.csv --truth-rate 1 \
  > soak.fifo &
sim_pid=$!
# the well case's filter and aids (tests/cli/stations.cmake): ZUPT from the
# detector, along-hole speed from the depth log, the borehole constraint;
# plus the height aid of the long static runs (tests/cli/long_runs.cmake)
"$bn" replay - --increments --rate 400 --lat 51.0794278 --lon -114.132858 --height 1106.6 \
  --attitude 0.3,-0.2,97.675 --zupt auto --depth soak_depth.csv --borehole 0.01 \
  --height-aid 1106.6 --output-rate 1 -o soak.csv < soak.fifo 2> soak_replay.err &
rp_pid=$!
while kill -0 "$rp_pid" 2> /dev/null; do
  rss=$(awk '/^VmRSS:/ { print $2 }' "/proc/$rp_pid/status" 2> /dev/null || true)
  [ -n "$rss" ] && echo "$(($(date +%s) - t0)) $rss" >> soak_rss.txt
  sleep 1
done
rc_rp=0
wait "$rp_pid" || rc_rp=$?
rc_sim=0
wait "$sim_pid" || rc_sim=$?
wall=$(($(date +%s) - t0))
rm -f soak.fifo
cat soak_replay.err
echo "simulate exit $rc_sim, replay exit $rc_rp, wall $wall s for $hours h at 400 Hz"
[ "$rc_sim" = 0 ] && [ "$rc_rp" = 0 ] || { echo "FAIL: a command failed"; exit 1; }

rows=$(($(wc -l < soak.csv) - 1))
echo "output rows: $rows (want $((secs + 1)))"
[ "$rows" -ge "$secs" ] || { echo "FAIL: output rows missing"; exit 1; }
if grep -qiE 'nan|inf' soak.csv; then
  echo "FAIL: a non-finite value in the output"
  grep -niE 'nan|inf' soak.csv | head -n 3
  exit 1
fi

n=$(wc -l < soak_rss.txt)
[ "$n" -ge 10 ] || { echo "FAIL: only $n memory samples"; exit 1; }
skip=$(( n / 20 > 0 ? n / 20 : 1 ))
read -r rss_start rss_end rss_max < <(awk -v s="$skip" 'NR == s { a = $2 } { b = $2; if ($2 > m) m = $2 }
  END { print a, b, m }' soak_rss.txt)
growth=$((rss_end - rss_start))
echo "replay VmRSS: $rss_start kB after 5 % of the run, $rss_end kB at the end, max $rss_max kB;" \
     "growth $growth kB (bound $max_growth kB), $n samples"
[ "$growth" -le "$max_growth" ] || { echo "FAIL: memory grows"; exit 1; }
[ $((rss_max - rss_start)) -le "$max_growth" ] || { echo "FAIL: memory peak grows"; exit 1; }

"$err" soak.csv soak_truth.csv "$max_h" "$end_h" || { echo "FAIL: errors beyond the bounds"; exit 1; }
echo "soak passed"
