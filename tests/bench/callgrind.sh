#!/bin/sh
# callgrind.sh BUILD_DIR [CALLS]: instructions per call of every case of
# tests/bench/bench_core, counted by valgrind's callgrind (repeatable: the
# same binary gives the same count on any x86-64 machine; not cycles).
# For each case it runs `bench_core CASE N` and `bench_core CASE 2N` under
#   valgrind --tool=callgrind --toggle-collect=FUNCTION
# which counts the instructions executed inside FUNCTION and everything it
# calls (libm included); the difference divided by N is the count per
# iteration (one iteration = one call, except borehole: its two scalar
# updates), free of the set-up's calls and of the first call's.
# Output: a Markdown table, one row per case (docs/benchmarks.md).
set -eu
build=${1:?usage: callgrind.sh BUILD_DIR [CALLS]}
calls=${2:-1000}
prog=$build/tests/bench_core
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
echo "| case | function | instructions per iteration | what |"
echo "|---|---|---|---|"
"$prog" --list | while read -r name fn per what; do
  count() {  # instructions inside $fn for `bench_core $name $1`
    valgrind --tool=callgrind --toggle-collect="$fn" --callgrind-out-file="$tmp/cg.out" \
        "$prog" "$name" "$1" > /dev/null 2> "$tmp/log.txt" || true
    ir=$(sed -n 's/.*Collected : \([0-9]*\).*/\1/p' "$tmp/log.txt")
    [ -n "$ir" ] || { echo "callgrind.sh: no count for $name" >&2; cat "$tmp/log.txt" >&2; exit 1; }
    echo "$ir"
  }
  # the difference of N and 2N iterations: a case's set-up may call the
  # same function (the filter cases run 10 s of filtering first)
  ir1=$(count "$calls")
  ir2=$(count $((2 * calls)))
  awk -v a="$ir1" -v b="$ir2" -v n="$calls" -v name="$name" -v fn="$fn" -v what="$what" \
      'BEGIN { printf "| %s | `%s` | %.0f | %s |\n", name, fn, (b - a) / n, what }'
done
