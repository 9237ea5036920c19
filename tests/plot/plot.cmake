# Tests of `borenav plot` and the SVG library (labels cli and plot).
#  - test_svg (unit): ticks, labels, escaping, equal aspect, reversed axes.
#  - test_plot_math (unit): attitude DCM, drilling angles, attitude error,
#    covariance ellipses against independent oracles.
#  - cli.plot.render.*: each kind of plot made from real borenav output (a
#    filtered and a free-inertial replay of the sample log, its truth, the
#    ISCWSA survey listings, an Allan table fixture), rendered to PNG by
#    headless Chromium and checked not blank by png_ink (zlib inflate: the
#    one test-only dependency, docs/cli.md "Plot test").  Skipped with
#    "SKIP: chromium not found" when chromium is missing; .ci/run installs it.
#  - cli.plot.*: bad input and usage: file:line messages, exit codes, no
#    output left behind.
target_link_libraries(test_svg PRIVATE bn_host)
target_link_libraries(test_plot_math PRIVATE bn_host)

find_package(ZLIB)
set(bn_plot_dir ${CMAKE_CURRENT_BINARY_DIR}/cli_plot)
file(MAKE_DIRECTORY ${bn_plot_dir})
set(bn_plot_src ${CMAKE_CURRENT_LIST_DIR})
set(bn_plot_start --rate 1 --lat 51.0794278 --lon -114.132858 --height 1106.6 --attitude 2,-1.5,30)

# inputs, made once by fixture tests
add_test(NAME cli.plot.setup.zupt
         COMMAND borenav_cli replay ${PROJECT_SOURCE_DIR}/data/sample_1hz.log ${bn_plot_start}
                 --zupt auto --height-aid 1106.6 -o ${bn_plot_dir}/zupt.csv)
add_test(NAME cli.plot.setup.free
         COMMAND borenav_cli replay ${PROJECT_SOURCE_DIR}/data/sample_1hz.log ${bn_plot_start}
                 --hold-height -o ${bn_plot_dir}/free.csv)
add_test(NAME cli.plot.setup.smooth
         COMMAND borenav_cli replay ${PROJECT_SOURCE_DIR}/data/sample_1hz.log ${bn_plot_start}
                 --zupt auto --height-aid 1106.6 --smooth -o ${bn_plot_dir}/smooth.csv)
set(bn_plot_setup cli.plot.setup.zupt cli.plot.setup.free cli.plot.setup.smooth)
foreach(w 1 2 3)
  add_test(NAME cli.plot.setup.iscwsa${w}
           COMMAND borenav_cli survey --plan ${PROJECT_SOURCE_DIR}/data/iscwsa/iscwsa_${w}.csv
                   -o ${bn_plot_dir}/iscwsa_${w}.csv)
  list(APPEND bn_plot_setup cli.plot.setup.iscwsa${w})
endforeach()
# a static LN-200 (simulated with its error model, 20 min at 10 Hz) and its
# Allan table as `borenav allan -o` writes it
add_test(NAME cli.plot.setup.static
         COMMAND borenav_cli simulate --preset static --imu ln200 --seed 7 --rate 10
                 -o ${bn_plot_dir}/static10.log)
add_test(NAME cli.plot.setup.allan
         COMMAND borenav_cli allan ${bn_plot_dir}/static10.log --rate 10 -o ${bn_plot_dir}/allan.csv)
set_tests_properties(cli.plot.setup.allan PROPERTIES DEPENDS cli.plot.setup.static)
list(APPEND bn_plot_setup cli.plot.setup.static cli.plot.setup.allan)
add_test(NAME cli.plot.setup.iscwsa1_ft
         COMMAND borenav_cli survey --plan ${PROJECT_SOURCE_DIR}/data/iscwsa/iscwsa_1.csv --units ft
                 -o ${bn_plot_dir}/iscwsa_1_ft.csv)
list(APPEND bn_plot_setup cli.plot.setup.iscwsa1_ft)
set_tests_properties(${bn_plot_setup} PROPERTIES FIXTURES_SETUP plot_inputs LABELS "cli;plot")

if(ZLIB_FOUND)
  add_executable(png_ink ${CMAKE_CURRENT_LIST_DIR}/png_ink.cpp)
  target_link_libraries(png_ink PRIVATE ZLIB::ZLIB)
  target_compile_options(png_ink PRIVATE ${BN_CXX_WARNINGS})
  set(bn_png_ink $<TARGET_FILE:png_ink>)
else()
  message(STATUS "zlib not found: the plot render tests check the SVG only (skip the PNG)")
  set(bn_png_ink "")
endif()

set(truth ${PROJECT_SOURCE_DIR}/data/sample_1hz_truth.csv)
# name, window W,H (= --size), then '|'-separated arguments after `plot`
function(bn_plot_render name window args)
  string(REPLACE "," "x" size "${window}")
  set(cmdargs "plot|${args}|--size|${size}")
  set(outopt -o)
  if(args MATCHES "^allan\\|")  # borenav allan's own plot (--svg)
    set(cmdargs "${args}")
    set(outopt --svg)
  endif()
  add_test(NAME cli.plot.render.${name}
           COMMAND ${CMAKE_COMMAND} -DCMD=$<TARGET_FILE:borenav_cli>
                   "-DARGS=${cmdargs}" -DOUT_OPT=${outopt} -DSVG=${bn_plot_dir}/${name}.svg
                   -DPNG=${bn_plot_dir}/${name}.png -DINK=${bn_png_ink} -DWINDOW=${window}
                   -P ${CMAKE_CURRENT_LIST_DIR}/scripts/render.cmake)
  set_tests_properties(cli.plot.render.${name} PROPERTIES LABELS "cli;plot"
                       FIXTURES_REQUIRED plot_inputs TIMEOUT 180
                       SKIP_REGULAR_EXPRESSION "SKIP: (chromium not found|png_ink was not built)")
endfunction()
set(z ${bn_plot_dir}/zupt.csv)
set(f ${bn_plot_dir}/free.csv)
set(sm ${bn_plot_dir}/smooth.csv)
bn_plot_render(plan 900,640 "${z}|${sm}|${f}|--truth|${truth}|--kind|plan|--labels|ZUPT+height,smoothed,free")
bn_plot_render(section 900,640 "${z}|--kind|section|--vs-azimuth|30|--ellipse-scale|100")
bn_plot_render(well 1200,560
  "${bn_plot_dir}/iscwsa_1.csv|${bn_plot_dir}/iscwsa_2.csv|${bn_plot_dir}/iscwsa_3.csv|--kind|well|--labels|ISCWSA 1,ISCWSA 2,ISCWSA 3")
bn_plot_render(angles 1000,900 "${z}|${f}|--truth|${truth}|--kind|angles")
bn_plot_render(angles_md 1000,600 "${bn_plot_dir}/iscwsa_1.csv|--kind|angles|--x|md_m")
# a listing in feet is drawn in metres: over the metre listing, one line
bn_plot_render(well_ft 1200,560 "${bn_plot_dir}/iscwsa_1.csv|${bn_plot_dir}/iscwsa_1_ft.csv|--kind|well|--labels|metres,feet")
bn_plot_render(errors 1000,900 "${z}|${sm}|${f}|--truth|${truth}|--kind|errors|--labels|filter,smoothed,free|--title|sample log: errors against the truth")
bn_plot_render(allan 1100,520 "${bn_plot_src}/allan_fixture.csv")
bn_plot_render(allan_table 1100,520 "${bn_plot_dir}/allan.csv|--kind|allan")
# borenav allan --svg, drawn by the same library
bn_plot_render(allan_own 1100,520 "allan|${bn_plot_dir}/static10.log|--rate|10")
# a listing with replay --survey-out's ellipse and sigma columns (synthetic)
bn_plot_render(listing_ellipses 1200,560
  "${bn_plot_src}/listing_ellipses.csv|--kind|well|--vs-azimuth|45|--ellipse-scale|10")
bn_plot_render(listing_angles 1000,600 "${bn_plot_src}/listing_ellipses.csv|--kind|angles")

# bad input and usage
set(d ${bn_plot_dir})
file(WRITE ${d}/no_position.csv "# a table without positions\nt_s,a_m\n0,1\n")
file(WRITE ${d}/bad_cell.csv "east_m,north_m,up_m\n0,0,0\n1,x,2\n")
file(WRITE ${d}/no_rows.csv "east_m,north_m,up_m\n")
file(WRITE ${d}/no_adev.csv "tau_s,m\n1,400\n")
file(WRITE ${d}/other_times.csv
     "t_s,lat_deg,lon_deg,h_m,pitch_deg,roll_deg,azimuth_deg\n0.5,51,-114,0,0,0,0\n")
function(bn_plot_expect name rc err_re args)
  set(out ${bn_plot_dir}/${name}.svg)
  add_test(NAME cli.plot.${name}
           COMMAND ${CMAKE_COMMAND} -DCMD=$<TARGET_FILE:borenav_cli> "-DARGS=plot|${args}|-o|${out}"
                   -DWANT_RC=${rc} "-DERR_RE=${err_re}" -DNO_FILE=${out} -DPRE_CLEAN=${out}
                   -P ${PROJECT_SOURCE_DIR}/tests/cli/scripts/expect.cmake)
  set_tests_properties(cli.plot.${name} PROPERTIES LABELS "cli;plot")
endfunction()
bn_plot_expect(no_position 1 "no_position\\.csv:2: no position columns" "${d}/no_position.csv")
bn_plot_expect(bad_cell 1 "bad_cell\\.csv:3: column 2: 'x' is not a finite number" "${d}/bad_cell.csv")
bn_plot_expect(no_rows 1 "no_rows\\.csv:1: no rows to plot" "${d}/no_rows.csv")
bn_plot_expect(no_adev 1 "no_adev\\.csv:1: no Allan deviation columns" "${d}/no_adev.csv|--kind|allan")
bn_plot_expect(no_x 1 "no_position\\.csv:2: no column 'md_m'" "${d}/no_position.csv|--kind|angles|--x|md_m")
bn_plot_expect(missing_file 3 "cannot open '[^']*no_such\\.csv'" "${d}/no_such.csv")
bn_plot_expect(bad_kind 2 "--kind: 'map': the valid values are plan, section, well, angles, errors, allan"
               "${d}/bad_cell.csv|--kind|map")
bn_plot_expect(errors_no_truth 2 "--kind errors needs --truth FILE" "${truth}|--kind|errors")
bn_plot_expect(errors_no_match 1 "other_times\\.csv: no row's t_s matches a row of the truth"
               "${d}/other_times.csv|--kind|errors|--truth|${truth}")
bn_plot_expect(labels_count 2 "--labels: 1 labels for 2 files" "${truth}|${truth}|--labels|a")
bn_plot_expect(no_file 2 "no FILE given" "--kind|plan")
# '-' reads stdin and the SVG goes to stdout by default
add_test(NAME cli.plot.stdin_stdout
         COMMAND ${CMAKE_COMMAND} -DCMD=$<TARGET_FILE:borenav_cli> "-DARGS=plot|-|--kind|section"
                 -DSTDIN=${truth} -DWANT_RC=0 "-DOUT_RE=^<\\?xml|vertical section|</svg>"
                 -P ${PROJECT_SOURCE_DIR}/tests/cli/scripts/expect.cmake)
set_tests_properties(cli.plot.stdin_stdout PROPERTIES LABELS "cli;plot")

# the README's picture is what its documented command makes
add_test(NAME cli.plot.readme_picture
         COMMAND ${CMAKE_COMMAND} -DCMD=$<TARGET_FILE:borenav_cli> -DSRC=${PROJECT_SOURCE_DIR}
                 -DWORK=${bn_plot_dir}/readme -P ${CMAKE_CURRENT_LIST_DIR}/scripts/readme_picture.cmake)
set_tests_properties(cli.plot.readme_picture PROPERTIES LABELS "cli;plot")
