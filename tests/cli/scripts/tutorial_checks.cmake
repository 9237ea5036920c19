# tutorial_checks.cmake: the numbers docs/tutorial.md quotes, per section,
# as ranges; included by tutorial_step.cmake after the section's commands
# ran (variables: STEP, WORK, FLOAT, out = the commands' stdout; functions
# expect, grab, traj, csv_row, fields).
#
# Why these ranges:
# - The commands are deterministic on one build, so a range is not there
#   for noise; it is there for (a) the float build (FLOAT=ON), whose
#   navigation differs from the double one by at most 3 % here (measured;
#   the two exceptions have their own ranges below), and (b) another libm,
#   which may round an exp or sin of the simulator differently and flip a
#   quantization step (data/README.md: the committed logs compare within
#   2 LSB).  Calibration and Allan figures are averages of committed data:
#   one unit of the last digit quoted.  Navigation figures: the quoted
#   value +-5 % (the tables quote 2-3 significant digits, so a change
#   beyond 5 % makes the printed figure wrong).  Figures that are errors
#   of free-inertial runs over tens of kilometres: +-10 %.
# - When a range fails after a deliberate change (a better filter, a new
#   error model), measure again, update the tutorial's table and its
#   explanation, and the range here, in the same commit.

# FIELDS(PREFIX): the comma-separated cells of the first output line that
# starts with PREFIX, in F_0, F_1, ...
function(fields prefix)
  string(REGEX MATCH "(^|\n)${prefix}[^\n]*" line "${out}")
  if(line STREQUAL "")
    message(STATUS "FAIL no line starting with '${prefix}'")
    set(failed 1 PARENT_SCOPE)
    return()
  endif()
  string(STRIP "${line}" line)
  string(REPLACE "," ";" cells "${line}")
  set(i 0)
  foreach(c IN LISTS cells)
    set(F_${i} "${c}" PARENT_SCOPE)
    math(EXPR i "${i} + 1")
  endforeach()
endfunction()
# NEAR(LABEL VALUE WANT REL): |VALUE - WANT| <= REL |WANT|
function(near label value want rel)
  # CMake has no floating-point arithmetic: form the bounds as strings by
  # scaling the quoted value with awk (present: the tutorial uses it)
  execute_process(COMMAND awk -v w=${want} -v r=${rel}
                  "BEGIN { d = (w < 0 ? -w : w) * r; printf \"%.10g;%.10g\", w - d, w + d }"
                  OUTPUT_VARIABLE b)
  list(GET b 0 lo)
  list(GET b 1 hi)
  expect("${label}" "${value}" ${lo} ${hi})
  set(failed ${failed} PARENT_SCOPE)
endfunction()

if(STEP STREQUAL "calibration")
  # Table 3.1: window means and SDs (m/s^2), Table 3.3: gyro means (deg/h)
  # of the window table; +-1 unit of the report's last digit
  foreach(w "1,5,1203;+x;8;9.801647;11;12.1832;14;0.001227"
            "2,1386,2585;-x;8;-9.799471;11;-11.0738;14;0.001222"
            "3,2678,3877;+y;9;9.815259;12;11.7458;15;0.001207"
            "4,4060,5259;-y;9;-9.817981;12;-11.7036;15;0.001179"
            "5,5352,6551;+z;10;9.807351;13;11.3813;16;0.001195"
            "6,6734,7932;-z;10;-9.810373;13;-12.1487;16;0.001210")
    list(GET w 0 pre)
    list(GET w 1 name)
    list(GET w 2 fi)
    list(GET w 3 fv)
    list(GET w 4 gi)
    list(GET w 5 gv)
    list(GET w 6 si)
    list(GET w 7 sv)
    fields("${pre},")
    near("window ${name} accelerometer mean" "${F_${fi}}" ${fv} 1.1e-7)
    near("window ${name} gyro mean" "${F_${gi}}" ${gv} 1e-5)
    near("window ${name} accelerometer SD" "${F_${si}}" ${sv} 1e-3)
  endforeach()
  # Tables 3.2, 3.4: up/down bias (m/s^2), scale factor, drift (deg/h)
  foreach(w "x;0.001088;-0.000784;0.5547" "y;-0.001361;0.000853;0.0211" "z;-0.001511;0.000062;-0.3837")
    list(GET w 0 ax)
    list(GET w 1 b)
    list(GET w 2 s)
    list(GET w 3 d)
    fields("${ax},")
    expect("up/down bias ${ax}" "${F_1}" ${b} ${b})
    expect("up/down scale factor ${ax}" "${F_2}" ${s} ${s})
    expect("up/down gyro drift ${ax}" "${F_3}" ${d} ${d})
  endforeach()
  # least squares biases, quoted to 1e-6 m/s^2
  fields("b_x_mps2,")
  near("lsq bias x" "${F_1}" 0.000747 0.0015)
  fields("b_y_mps2,")
  near("lsq bias y" "${F_1}" -0.001466 0.0005)
  fields("b_z_mps2,")
  near("lsq bias z" "${F_1}" -0.001578 0.0005)
  # Allan white noise of the +z hold, quoted to 3 digits
  foreach(w "wx;0.0695" "wy;0.0664" "wz;0.0696" "fx;0.0718" "fy;0.0692" "fz;0.0688")
    list(GET w 0 ch)
    list(GET w 1 v)
    grab("\n${ch} +[-0-9.e]+ [^ ]+ +([0-9.]+) ")
    near("Allan white noise ${ch}" "${OUT_1}" ${v} 0.002)
  endforeach()

elseif(STEP STREQUAL "flp")
  # the alignment's attitude (first row) and after 20 min (last row)
  foreach(w "0;-0.0101;0.0038;6.04;-0.0025;4943" "50;-0.0100;0.0049;4.95;0.0004;3078"
            "300;-0.0100;0.0045;5.99;-0.0027;4928")
    list(GET w 0 m)
    list(GET w 1 dp)
    list(GET w 2 dr)
    list(GET w 3 azi)
    list(GET w 4 dazi)
    list(GET w 5 h)
    csv_row(align_flp${m}.csv 1)
    set(p0 ${CSV_pitch_deg})
    set(r0 ${CSV_roll_deg})
    set(a0 ${CSV_azimuth_deg})
    csv_row(align_flp${m}.csv -1)
    # errors against the truth's 0.3, -0.2 deg, quoted to 1e-4 deg
    execute_process(COMMAND awk -v p=${p0} -v r=${r0} -v a0=${a0} -v a1=${CSV_azimuth_deg}
                    "BEGIN { printf \"%.6f;%.6f;%.6f\", p - 0.3, r + 0.2, a1 - a0 }" OUTPUT_VARIABLE e)
    list(GET e 0 ep)
    list(GET e 1 er)
    list(GET e 2 ea)
    near("M=${m} pitch error" ${ep} ${dp} 0.01)
    near("M=${m} roll error" ${er} ${dr} 0.03)
    # the azimuth change over 20 min: quoted to 1e-4 deg; +-2e-4 deg
    # (float rounds the attitude at about 1e-5 deg per step)
    execute_process(COMMAND awk -v x=${dazi} "BEGIN { printf \"%.6f;%.6f\", x - 2e-4, x + 2e-4 }"
                    OUTPUT_VARIABLE b)
    list(GET b 0 lo)
    list(GET b 1 hi)
    expect("M=${m} azimuth change over 20 min" ${ea} ${lo} ${hi})
    traj(align_flp${m}.csv static30_truth.csv)
    near("M=${m} largest azimuth error" ${E_AZI} ${azi} 0.01)
    near("M=${m} horizontal error after 20 min" ${E_ENDH} ${h} 0.05)
  endforeach()

elseif(STEP STREQUAL "lab")
  traj(lab_free.csv data/sim/lab_1hz_truth.csv)
  if(FLOAT)
    # float: the attitude update's rounding on the turns (data/README.md,
    # "Float build"): measured 0.07 m horizontal, 0.04 m vertical
    expect("error-free free inertial, largest horizontal (float)" ${E_MAXH} 0 0.12)
    expect("error-free free inertial, largest vertical (float)" ${E_UP} 0 0.25)
  else()
    near("error-free free inertial, largest horizontal" ${E_MAXH} 0.04 0.26)
    near("error-free free inertial, largest vertical" ${E_UP} 0.147 0.05)
  endif()
  traj(lab_aligned.csv data/sim/lab_1hz_truth.csv)
  near("aligned, largest horizontal" ${E_MAXH} 78.7 0.05)
  near("aligned, largest vertical" ${E_UP} 0.053 0.1)
  near("aligned, largest azimuth" ${E_AZI} 5.40 0.02)
  near("aligned, end horizontal" ${E_ENDH} 10.8 0.05)
  traj(lab_true_start.csv data/sim/lab_1hz_truth.csv)
  near("true start, largest horizontal" ${E_MAXH} 78.8 0.05)
  near("true start, largest vertical" ${E_UP} 0.049 0.1)
  near("true start, largest azimuth" ${E_AZI} 0.79 0.05)
  near("true start, end horizontal" ${E_ENDH} 5.8 0.05)

elseif(STEP STREQUAL "vibration")
  set(T data/imu/vibration_test_ln200_1hz_truth.csv)
  traj(vib_height_only.csv ${T})
  # free of ZUPT: tens of kilometres, +-10 %; the end east +-15 %: it is
  # the small part of a 26 km error (4.0 km), so the float build's 0.3 % of
  # the whole (measured: -25.68 km / 4.08 km against -25.62 km / 3.99 km)
  # is 2.3 % of it, and another libm's flipped quantization step may move it
  # by several times that
  near("height only, end north" ${E_ENDN} -25600 0.1)
  near("height only, end east" ${E_ENDE} 3990 0.15)
  near("height only, largest horizontal" ${E_MAXH} 25900 0.1)
  near("height only, largest azimuth" ${E_AZI} 6.78 0.05)
  # name; end north; end east; largest horizontal; largest vertical; largest azimuth
  foreach(w "fixed_noise;-2407;-334;2495;0.49;5.60" "forward;-55.7;-69.0;390;0.036;6.49"
            "backward;-55.7;-69.0;291;0.36;6.49" "smoothed;-55.7;-69.0;88.7;0.024;6.12")
    list(GET w 0 r)
    list(GET w 1 n)
    list(GET w 2 e)
    list(GET w 3 h)
    list(GET w 4 u)
    list(GET w 5 a)
    traj(vib_${r}.csv ${T})
    near("${r}, end north" ${E_ENDN} ${n} 0.05)
    near("${r}, end east" ${E_ENDE} ${e} 0.05)
    near("${r}, largest horizontal" ${E_MAXH} ${h} 0.05)
    near("${r}, largest vertical" ${E_UP} ${u} 0.1)
    near("${r}, largest azimuth" ${E_AZI} ${a} 0.02)
  endforeach()

elseif(STEP STREQUAL "temperature")
  # the accelerometer and gyro means of the five windows, in output order
  string(REGEX MATCHALL "\n(f[xyz]) +(-?[0-9.e-]+) m/s" acc "${out}")
  string(REGEX MATCHALL "\n(w[xyz]) +(-?[0-9.e-]+) deg/h +([0-9.]+)" gyr "${out}")
  list(LENGTH acc na)
  list(LENGTH gyr ng)
  expect("accelerometer means found" ${na} 15 15)
  expect("gyro means found" ${ng} 15 15)
  if(na EQUAL 15 AND ng EQUAL 15)
    set(a "")
    foreach(x IN LISTS acc)
      string(REGEX REPLACE ".* +(-?[0-9.e-]+) m/s" "\\1" v "${x}")
      list(APPEND a ${v})
    endforeach()
    set(g "")
    set(wn "")
    foreach(x IN LISTS gyr)
      string(REGEX REPLACE ".* +(-?[0-9.e-]+) deg/h +([0-9.]+)" "\\1;\\2" v "${x}")
      list(GET v 0 v0)
      list(GET v 1 v1)
      list(APPEND g ${v0})
      list(APPEND wn ${v1})
    endforeach()
    # windows: 0 room 0-300, 1 room 300-720, 2 fast 300-720, 3 room 300-2420, 4 slow 300-2420
    foreach(ax 0 1 2)
      math(EXPR i1 "3 + ${ax}")
      math(EXPR i2 "6 + ${ax}")
      math(EXPR i3 "9 + ${ax}")
      math(EXPR i4 "12 + ${ax}")
      list(GET a ${i1} r1)
      list(GET a ${i2} f1)
      list(GET a ${i3} r2)
      list(GET a ${i4} s2)
      list(GET g ${i1} gr)
      list(GET g ${i2} gf)
      list(GET wn ${i1} nr)
      list(GET wn ${i2} nf)
      execute_process(COMMAND awk -v r1=${r1} -v f1=${f1} -v r2=${r2} -v s2=${s2} -v gr=${gr}
                      -v gf=${gf} -v nr=${nr} -v nf=${nf}
                      "BEGIN { printf \"%.3f;%.3f;%.4f;%.4f\", (f1 - r1) / 9.80665e-6, (s2 - r2) / 9.80665e-6, (gf > gr ? gf - gr : gr - gf), nf / nr }"
                      OUTPUT_VARIABLE d)
      list(GET d 0 fast)
      list(GET d 1 slow)
      list(GET d 2 dg)
      list(GET d 3 ratio)
      # the model's 100 ug per deg C/min: 757 and 150 ug (quoted to 1 ug)
      near("accelerometer ${ax} shift, fast ramp (ug)" ${fast} 757 0.002)
      near("accelerometer ${ax} shift, slow ramp (ug)" ${slow} 150 0.006)
      expect("gyro ${ax} mean change, fast ramp (deg/h)" ${dg} 0 0.1)
      # white noise ratio, fast ramp window (mean 48.5 deg C): the model's 1.265
      near("gyro ${ax} noise ratio, fast ramp" ${ratio} 1.28 0.03)
    endforeach()
  endif()
  foreach(w "room;0.05;0.13" "oven_fast;0.27;0.34" "oven_slow;0.12;0.13")
    list(GET w 0 r)
    list(GET w 1 h)
    list(GET w 2 az)
    traj(temp_${r}.csv static45_truth.csv)
    # quoted to 0.01 m / 0.01 deg: +-0.015 absolute
    execute_process(COMMAND awk -v h=${h} -v a=${az}
                    "BEGIN { printf \"%.3f;%.3f;%.3f;%.3f\", h - 0.015, h + 0.015, a - 0.015, a + 0.015 }"
                    OUTPUT_VARIABLE b)
    list(GET b 0 hl)
    list(GET b 1 hh)
    list(GET b 2 al)
    list(GET b 3 ah)
    expect("${r}, largest horizontal" ${E_MAXH} ${hl} ${hh})
    expect("${r}, largest azimuth" ${E_AZI} ${al} ${ah})
  endforeach()
elseif(STEP STREQUAL "readme-walk")
  # README.md: "7 survey stations ... the last at MD 150 m within 0.13 m of
  # the plan's minimum-curvature position"; bound 0.2 m (the stations'
  # horizontal 1-sigma there is 0.26 m: a change of the filter that moves
  # them by more than the README says should update it)
  file(STRINGS ${WORK}/stations.csv st)
  list(LENGTH st n)
  expect("station rows (with the header)" ${n} 8 8)
  csv_row(stations.csv -1)
  set(sn ${CSV_north_m})
  set(se ${CSV_east_m})
  set(smd ${CSV_md_m})
  csv_row(plan_listing.csv -1)
  expect("last station MD" ${smd} 149.99 150.01)
  execute_process(COMMAND awk -v a=${sn} -v b=${se} -v c=${CSV_north_m} -v d=${CSV_east_m}
                  "BEGIN { printf \"%.4f\", sqrt((a - c)^2 + (b - d)^2) }" OUTPUT_VARIABLE dh)
  expect("last station vs plan, horizontal (m)" ${dh} 0 0.2)
else()
  message(FATAL_ERROR "tutorial_checks.cmake: no checks for step ${STEP}")
endif()
