#!/usr/bin/env bash
# parallel.sh BORENAV DATA_DIR WORK_DIR: the docs/cli.md example of many logs
# in parallel (xargs -P 2, and GNU parallel when it is installed), checked
# byte for byte against one sequential run of the same log.
set -euo pipefail
borenav=$1 data=$2 work=$3
rm -rf "$work"
mkdir -p "$work/logs"
for k in 1 2 3 4; do cp "$data/sample_1hz.log" "$work/logs/run$k.log"; done
start=(--rate 1 --lat 51.0794278 --lon -114.132858 --height 1106.6 --attitude 2,-1.5,30)
"$borenav" replay "$data/sample_1hz.log" "${start[@]}" --hold-height --quiet -o "$work/ref.csv"

# the documented form: one process per log, two at a time
cd "$work"
ls logs/*.log | xargs -P 2 -I{} "$borenav" replay {} "${start[@]}" --hold-height --quiet -o {}.csv
for k in 1 2 3 4; do
  cmp "ref.csv" "logs/run$k.log.csv"
done
ls logs/*.part 2>/dev/null && { echo "a .part file was left behind"; exit 1; }
echo "xargs -P 2: 4 logs, each output identical to the sequential run"

# a failing run among them: xargs exits 123, the good outputs are complete
printf '0 0 7.29e-5 0 zero 9.81\n' > logs/bad.log
set +e
ls logs/*.log | xargs -P 2 -I{} "$borenav" replay {} "${start[@]}" --hold-height --quiet -o {}.csv 2> err.txt
rc=$?
set -e
[ "$rc" = 123 ] || { echo "xargs exit $rc, want 123"; exit 1; }
grep -q "logs/bad.log:1: column 5 (fy): 'zero' is not a number" err.txt
[ ! -e logs/bad.log.csv ] || { echo "the failed run left an output"; exit 1; }
echo "xargs -P 2 with a bad log: exit 123, the bad log named, no output for it"
rm logs/bad.log

if command -v parallel > /dev/null; then
  rm -f logs/*.csv
  parallel -j 2 "$borenav" replay {} "${start[@]}" --hold-height --quiet -o {.}.csv ::: logs/*.log
  for k in 1 2 3 4; do cmp ref.csv "logs/run$k.csv"; done
  echo "GNU parallel -j 2: identical too"
else
  echo "GNU parallel is not installed: its form is not checked here"
fi
