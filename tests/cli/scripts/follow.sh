#!/bin/sh
# follow.sh BORENAV DATA_DIR WORK_DIR: borenav replay --follow on a log that
# grows while it runs (tests/cli/follow.cmake says what is checked and why).
set -u
B=$1
D=$2
W=$3
rm -rf "$W" && mkdir -p "$W" && cd "$W" || exit 1
L=$D/sim/well_1hz.log
ARGS="--rate 1 --lat 51.0794278 --lon -114.132858 --height 1106.6 --attitude 0,0,60 --zupt auto --depth $D/sim/well_1hz_depth.csv --borehole 0.01 --stations auto"
fail() { echo "FAIL: $*"; exit 1; }
# the wait between a write and its check, s (FOLLOW_WAIT_S, default 1; .ci/run's
# memcheck phase sets 5: memcheck is 20-50x slower); every pause scales with it
S=${FOLLOW_WAIT_S:-1}

# the reference: the complete log
$B replay "$L" $ARGS --survey-out ref_st.csv -o ref.csv 2>/dev/null || fail "reference replay"
total=$(wc -l < "$L")
headers=$(grep -c '^#' "$L")

# 1. a regular file appended to in 8 chunks, S s apart (idle limit 3 S)
: > grow.log
$B replay grow.log $ARGS --survey-out st.csv --follow --follow-idle $((3 * S)) -o out.csv 2> err.txt &
pid=$!
n=0
chunk=$(( (total + 7) / 8 ))
while [ $n -lt $total ]; do
  sed -n "$((n + 1)),$((n + chunk))p" "$L" >> grow.log
  n=$((n + chunk))
  [ $n -gt $total ] && n=$total
  sleep $S
  # every sample appended has its row: header + initial state + one per sample
  want=$(( n - headers + 2 ))
  got=$(wc -l < out.csv)
  echo "appended $n lines: $got rows (want $want), station listing $(cat st.csv 2>/dev/null | wc -l) lines"
  [ "$got" -eq "$want" ] || fail "after $n lines the output has $got lines, not $want (latency over $S s?)"
  # the stations listed so far are the complete run's first ones (the last
  # may still be replaced: the second position of an indexed connection)
  if [ -f st.csv ]; then
    k=$(( $(wc -l < st.csv) - 1 ))
    head -n $k st.csv > st_head.csv
    head -n $k ref_st.csv | cmp -s - st_head.csv || fail "after $n lines the station listing is not the complete run's start"
  fi
  # by the well's middle (3 stations closed in the complete run) some are listed
  if [ $((2 * n)) -ge $total ] && [ "$(cat st.csv 2>/dev/null | wc -l)" -lt 3 ]; then
    fail "halfway through, fewer than 2 stations listed"
  fi
done
wait $pid || fail "the following replay failed: $(cat err.txt)"
cat err.txt
grep -q "input ended (idle)" err.txt || fail "the follow did not end by the idle limit"
cmp out.csv ref.csv || fail "the followed trajectory differs from the complete log's"
cmp st.csv ref_st.csv || fail "the followed station listing differs from the complete log's"

# 2. a pipe: rows appear before the writer is done
( sed -n "1,1000p" "$L"; sleep $((2 * S)); sed -n "1001,\$p" "$L" ) | $B replay - $ARGS --survey-out pst.csv --follow -o pipe.csv 2>/dev/null &
pid=$!
sleep $S
got=$(wc -l < pipe.csv)
want=$(( 1000 - headers + 2 ))
echo "pipe: after the first 1000 lines $got rows (want $want)"
[ "$got" -eq "$want" ] || fail "pipe: $got rows while the writer waits, not $want"
wait $pid || fail "the piped follow failed"
cmp pipe.csv ref.csv || fail "the piped trajectory differs"

# 3. a log truncated under the replay: exit 1, the reason on stderr
sed -n "1,500p" "$L" > trunc.log
$B replay trunc.log $ARGS --survey-out tst.csv --follow -o trunc.csv 2> terr.txt &
pid=$!
sleep $S
: > trunc.log
wait $pid
rc=$?
cat terr.txt
[ $rc -eq 1 ] || fail "truncated log: exit $rc, not 1"
grep -q "shrank" terr.txt || fail "truncated log: no reason given"

# 4. SIGINT ends a follow without an idle limit as a complete log would
sed -n "1,302p" "$L" > sig.log
$B replay sig.log $ARGS --survey-out sst.csv --follow -o sig.csv 2> serr.txt &
pid=$!
sleep $S
kill -INT $pid
wait $pid
rc=$?
[ $rc -eq 0 ] || fail "SIGINT: exit $rc, not 0"
grep -q "input ended (signal)" serr.txt || fail "SIGINT: not reported as the end"
[ "$(wc -l < sig.csv)" -eq $(( 302 - headers + 2 )) ] || fail "SIGINT: not every sample read has its row"
[ -f sst.csv ] || fail "SIGINT: no station listing written at the end"

# 5. refused combinations
$B replay grow.log $ARGS --follow --smooth -o x.csv 2>/dev/null
[ $? -eq 2 ] || fail "--follow --smooth was not refused"
$B replay grow.log $ARGS --follow-idle 1 -o x.csv 2>/dev/null
[ $? -eq 2 ] || fail "--follow-idle without --follow was not refused"
echo "follow: all checks passed"
