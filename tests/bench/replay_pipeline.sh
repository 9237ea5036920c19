#!/bin/sh
# replay_pipeline.sh BUILD_DIR [HOURS] [RUNS]: throughput of the whole
# `borenav replay` pipeline on a 400 Hz log of HOURS (default 1) hours:
# parse, calibrate (a calibration file with biases and misalignments),
# low-pass (--lowpass-cutoff 0.02), stationary detector, mechanization with
# coning and sculling, prediction at 10 Hz with ZUPT/ZARU while stationary
# (--zupt auto), rows at 1 Hz (to a file) and at every sample (--output-rate
# 400, to /dev/null: the comparison with KF-GINS, docs/benchmarks.md).
# The log is the closed-form motion of tests/tools/gen_ln200 (600 s at rest,
# then turns and rests), made in a temporary directory removed after.
# Prints, per run, wall time and CPU time (user + sys, /usr/bin/time) and
# samples per CPU second; the best of RUNS (default 3) is the figure.
set -eu
build=${1:?usage: replay_pipeline.sh BUILD_DIR [HOURS] [RUNS]}
hours=${2:-1}
runs=${3:-3}
gen=$build/tests/gen_ln200
cli=$build/cli/borenav
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
secs=$((hours * 3600))
n=$((secs * 400))
"$gen" --rate 400 --duration "$secs" --repeat $(( (secs + 899) / 900 )) -o "$tmp/log.txt"
cat > "$tmp/cal.cfg" <<'CAL'
format = borenav-calibration-1
accel_bias_mps2 = 0.0018113265329197268 -0.00091151649726136611 0.0017246720708778351
accel_sm = -0.00041083608994611721 0.00029295205708857732 -0.000206688805472468 0.00015223386610497907 -0.00062223916517589338 0.00025085464548932801 -9.9578983805126531e-05 0.00020471233624095634 -0.00035369697129451636
gyro_bias_dph = -0.15611190086338461 -0.48338660733233113 0.72472312634397595
CAL
cat "$tmp/log.txt" > /dev/null  # into the page cache
for rate in 1 400; do
  for r in $(seq "$runs"); do
    if [ "$rate" = 1 ]; then out="-o $tmp/out.csv"; else out=""; fi
    # shellcheck disable=SC2086
    /usr/bin/time -f "%e %U %S" "$cli" replay "$tmp/log.txt" --rate 400 --lat 51.0794278 \
        --lon -114.132858 --height 1106.6 --attitude 2,-1.5,30 --calibration "$tmp/cal.cfg" \
        --lowpass-cutoff 0.02 --zupt auto --output-rate "$rate" --quiet $out \
        > /dev/null 2> "$tmp/time.txt"
    tail -1 "$tmp/time.txt" | awk -v n="$n" -v rate="$rate" -v h="$hours" \
        '{ cpu = $2 + $3; printf "replay %s h, rows at %s Hz: wall %.2f s, cpu %.2f s (user %.2f, sys %.2f): %.3g samples per cpu second\n", h, rate, $1, cpu, $2, $3, n / cpu }'
  done
done
