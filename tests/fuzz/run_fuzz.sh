#!/usr/bin/env bash
# run_fuzz.sh: run every libFuzzer target of tests/fuzz for a bounded time.
#   tests/fuzz/run_fuzz.sh BUILD_DIR SECONDS_PER_TARGET [TARGET...]
# Each target starts from a copy of its corpus tests/fuzz/corpus/<target>/
# in a scratch directory (the checkout is not written), runs for the given
# time with a 10 s limit per input and 2 GB of memory, two targets at a time
# (the machine's 2 cores).  A crash, leak, sanitizer report, timeout or
# out-of-memory leaves its reproducer in SCRATCH/<target>/art/ and the script
# exits 1 after printing the report; reproduce with
#   BUILD_DIR/tests/fuzz/<target> REPRODUCER
# The mutation seed is FUZZ_SEED (default 1), so a CI run is repeated by
# running this again: the same inputs, nearly (libFuzzer still varies with
# timing: two runs of 60000 inputs at one seed differ by a few features).
# Exploration beyond the CI's minute per target: FUZZ_SEED=0 (libFuzzer
# picks one) and a longer time; docs/reliability.md "Fuzzing".
set -euo pipefail
build=${1:?build dir}
secs=${2:?seconds per target}
seed=${FUZZ_SEED:-1}
shift 2
src=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
targets=("$@")
if [ ${#targets[@]} -eq 0 ]; then
  targets=(fuzz_ln200_log fuzz_table_io fuzz_scenario fuzz_imu_spec fuzz_calib_file
           fuzz_mech_step fuzz_nav_step)
fi
scratch=${FUZZ_SCRATCH:-$(mktemp -d)}
bin=$(cd "$build/tests/fuzz" && pwd)

run_one() {
  local t=$1 d=$scratch/$1
  mkdir -p "$d/corpus" "$d/art"
  cp "$src/corpus/$t/"* "$d/corpus/"
  local rc=0
  (cd "$d" && TMPDIR=$d "$bin/$t" -max_total_time="$secs" -seed="$seed" -timeout=10 -rss_limit_mb=2048 \
     -print_final_stats=1 -artifact_prefix="$d/art/" corpus > log.txt 2>&1) || rc=$?
  echo "$rc" > "$d/rc"
}

pids=()
for t in "${targets[@]}"; do
  run_one "$t" &
  pids+=($!)
  if [ ${#pids[@]} -ge 2 ]; then wait "${pids[0]}"; pids=("${pids[@]:1}"); fi
done
wait

fail=0
for t in "${targets[@]}"; do
  d=$scratch/$t
  rc=$(cat "$d/rc")
  runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$d/log.txt" | grep -o '[0-9]*$' || echo '?')
  cov=$(grep -o 'cov: [0-9]*' "$d/log.txt" | tail -n 1 || true)
  echo "$t: exit $rc, $runs inputs in $secs s, $cov, corpus $(ls "$d/corpus" | wc -l) inputs"
  if [ "$rc" != 0 ] || [ -n "$(ls -A "$d/art")" ]; then
    fail=1
    echo "--- $t FAILED; reproducer(s) in $d/art:"
    ls -l "$d/art"
    grep -A40 -m1 'ERROR\|==ERROR\|runtime error\|deadly signal\|timeout' "$d/log.txt" | head -n 60 || tail -n 40 "$d/log.txt"
  fi
done
exit $fail
