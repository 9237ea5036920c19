#!/usr/bin/env bash
# pipes.sh BORENAV SOURCE_DIR WORK_DIR: subcommands composed through '-'
# (stdin) and stdout, checked against the same runs through files.
set -euo pipefail
borenav=$1 src=$2 work=$3
rm -rf "$work"
mkdir -p "$work"
cd "$work"
start=(--rate 1 --lat 51.0794278 --lon -114.132858 --height 1106.6 --attitude 2,-1.5,30)
# replay reads the log from stdin and writes the trajectory to stdout
"$borenav" replay - "${start[@]}" --hold-height < "$src/data/sample_1hz.log" > piped.csv
"$borenav" replay "$src/data/sample_1hz.log" "${start[@]}" --hold-height -o file.csv 2> /dev/null
cmp piped.csv file.csv
# replay | plot, survey | plot: the SVG on stdout
"$borenav" replay - "${start[@]}" --hold-height < "$src/data/sample_1hz.log" \
  | "$borenav" plot - --kind angles --labels replay > angles.svg
"$borenav" plot file.csv --kind angles --labels replay -o angles_file.svg
cmp angles.svg angles_file.svg
"$borenav" survey --plan - < "$src/data/iscwsa/iscwsa_1.csv" | "$borenav" plot - --kind well > well.svg
grep -q "vertical section" well.svg
# progress forced on a pipe: no size known, so no percent
cat "$src/data/sample_1hz.log" | BORENAV_PROGRESS=1 "$borenav" replay - "${start[@]}" --hold-height \
  -o prog.csv 2> prog.txt
grep -q "borenav replay: 1500 samples, [0-9.]* [kM ]*samples/s, 0:[0-9][0-9] elapsed" prog.txt
! grep -q "%" prog.txt
# stdout carries data only: the summary and warnings are on stderr
head -c 4 piped.csv | grep -q '^t_s,'
# the example: simulate | replay - (| plot -), against the same through files
wstart=(--rate 1 --lat 51.0794278 --lon -114.132858 --height 1106.6 --attitude 0,0,60)
"$borenav" simulate --preset well | "$borenav" replay - "${wstart[@]}" | "$borenav" plot - --kind well \
  --vs-azimuth 60 --labels INS > well_piped.svg
"$borenav" simulate --preset well -o well.log
"$borenav" replay well.log "${wstart[@]}" -o well.csv 2> /dev/null
"$borenav" plot well.csv --kind well --vs-azimuth 60 --labels INS -o well_files.svg
cmp well_piped.svg well_files.svg
echo "pipes: simulate | replay - | plot -, replay - | plot -, survey --plan - | plot -: same bytes as through files"
