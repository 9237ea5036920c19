# Survey tests (issue 4): the ISCWSA unit test's link and data path, the
# `borenav survey` golden listings (label golden) and CLI checks (label cli).
# Expected listings: tests/golden/survey/ (README there); regenerate them with
#   cmake --build BUILD --target survey_golden
# and review the diff.
target_link_libraries(test_survey_iscwsa PRIVATE bn_host)
target_compile_definitions(test_survey_iscwsa PRIVATE BN_DATA_DIR="${PROJECT_SOURCE_DIR}/data")

add_executable(survey_compare ${CMAKE_CURRENT_SOURCE_DIR}/golden/survey_compare.cpp)
target_link_libraries(survey_compare PRIVATE bn_host)
target_compile_options(survey_compare PRIVATE ${BN_CXX_WARNINGS})

set(bn_sv_cli $<TARGET_FILE:borenav_cli>)
set(bn_sv_cmp $<TARGET_FILE:survey_compare>)
set(bn_sv_exp ${CMAKE_CURRENT_SOURCE_DIR}/golden/survey)
set(bn_sv_out ${CMAKE_CURRENT_BINARY_DIR}/survey_out)
set(bn_sv_data ${PROJECT_SOURCE_DIR}/data/iscwsa)
file(MAKE_DIRECTORY ${bn_sv_out})

# Golden tolerances: one unit of the last written decimal (lengths and DLS 4
# decimals, angles 6), so a last-digit flip from a different libm passes and
# any real change fails.  The published-TVD tolerances are justified in
# tests/unit/test_survey_iscwsa.cpp (0.006, 0.011, 0.04 m).
set(bn_sv_tol md_m=1e-4 inc_deg=1e-6 azi_deg=1e-6 tvd_m=1e-4 north_m=1e-4 east_m=1e-4
    dls_deg30m=1e-4 vs_m=1e-4)
set(bn_sv_pub_1 0.006)
set(bn_sv_pub_2 0.011)
set(bn_sv_pub_3 0.04)

foreach(w 1 2 3)
  set(name golden.survey_iscwsa_${w})
  add_test(NAME ${name}.run COMMAND ${bn_sv_cli} survey --plan ${bn_sv_data}/iscwsa_${w}.csv
           -o ${bn_sv_out}/iscwsa_${w}.csv)
  set_tests_properties(${name}.run PROPERTIES LABELS "golden;cli" FIXTURES_SETUP sv_${w})
  # against the committed listing
  add_test(NAME ${name}.expected COMMAND ${bn_sv_cmp} ${bn_sv_exp}/iscwsa_${w}.csv
           ${bn_sv_out}/iscwsa_${w}.csv ${bn_sv_tol})
  # against the TVD published with the well
  add_test(NAME ${name}.published COMMAND ${bn_sv_cmp} --published ${bn_sv_data}/iscwsa_${w}.csv
           ${bn_sv_out}/iscwsa_${w}.csv ${bn_sv_pub_${w}})
  # the listing read back as a plan gives the same listing, value for value
  add_test(NAME ${name}.readback_run COMMAND ${bn_sv_cli} survey --plan ${bn_sv_out}/iscwsa_${w}.csv
           -o ${bn_sv_out}/iscwsa_${w}_readback.csv)
  set_tests_properties(${name}.readback_run PROPERTIES LABELS "golden;cli" FIXTURES_REQUIRED sv_${w}
                       FIXTURES_SETUP sv_${w}_rb)
  add_test(NAME ${name}.readback COMMAND ${bn_sv_cmp} ${bn_sv_out}/iscwsa_${w}.csv
           ${bn_sv_out}/iscwsa_${w}_readback.csv)
  set_tests_properties(${name}.readback PROPERTIES LABELS golden FIXTURES_REQUIRED sv_${w}_rb)
  set_tests_properties(${name}.expected ${name}.published PROPERTIES LABELS golden
                       FIXTURES_REQUIRED sv_${w})
endforeach()

# Feet in and out: well #2 is published in feet (md_ft, tvd_ft)
add_test(NAME golden.survey_iscwsa_2_ft.run COMMAND ${bn_sv_cli} survey --plan ${bn_sv_data}/iscwsa_2.csv
         --plan-units ft --units ft -o ${bn_sv_out}/iscwsa_2_ft.csv)
set_tests_properties(golden.survey_iscwsa_2_ft.run PROPERTIES LABELS "golden;cli" FIXTURES_SETUP sv_2ft)
add_test(NAME golden.survey_iscwsa_2_ft.expected COMMAND ${bn_sv_cmp} ${bn_sv_exp}/iscwsa_2_ft.csv
         ${bn_sv_out}/iscwsa_2_ft.csv md_ft=1e-4 inc_deg=1e-6 azi_deg=1e-6 tvd_ft=1e-4 north_ft=1e-4
         east_ft=1e-4 dls_deg100ft=1e-4 vs_ft=1e-4)
# 0.011 m = 0.0361 ft
add_test(NAME golden.survey_iscwsa_2_ft.published COMMAND ${bn_sv_cmp} --published
         ${bn_sv_data}/iscwsa_2.csv ${bn_sv_out}/iscwsa_2_ft.csv 0.0361 --ft)
set_tests_properties(golden.survey_iscwsa_2_ft.expected golden.survey_iscwsa_2_ft.published
                     PROPERTIES LABELS golden FIXTURES_REQUIRED sv_2ft)

# Tie-on inside well #1 at its 2400 m station, in the hold (DLS 0 there, as
# on a tie-on row), with the values of the full listing: every row from there
# on agrees with the full listing to the 4-decimal rounding of the tie-on
# values (5e-5 m) plus that of the rows (5e-5 m), hence 1.5e-4.
add_test(NAME golden.survey_tie_on.run COMMAND ${bn_sv_cli} survey --plan ${bn_sv_data}/iscwsa_1.csv
         --tie-on 2400,60,75,2094.2940,178.4625,666.0309 -o ${bn_sv_out}/iscwsa_1_tie.csv)
set_tests_properties(golden.survey_tie_on.run PROPERTIES LABELS "golden;cli" FIXTURES_SETUP sv_tie)
add_test(NAME golden.survey_tie_on.vs_full COMMAND ${bn_sv_cmp} ${bn_sv_exp}/iscwsa_1.csv
         ${bn_sv_out}/iscwsa_1_tie.csv --subset md_m=0 inc_deg=0 azi_deg=0 tvd_m=1.5e-4 north_m=1.5e-4
         east_m=1.5e-4 dls_deg30m=1e-4 vs_m=1.5e-4)
set_tests_properties(golden.survey_tie_on.vs_full PROPERTIES LABELS golden FIXTURES_REQUIRED sv_tie)

# Vertical section along 75 deg (the well's azimuth)
add_test(NAME golden.survey_vs.run COMMAND ${bn_sv_cli} survey --plan ${bn_sv_data}/iscwsa_1.csv
         --vs-azimuth 75 -o ${bn_sv_out}/iscwsa_1_vs75.csv)
set_tests_properties(golden.survey_vs.run PROPERTIES LABELS "golden;cli" FIXTURES_SETUP sv_vs)
add_test(NAME golden.survey_vs.check COMMAND ${bn_sv_cmp} --vs ${bn_sv_out}/iscwsa_1_vs75.csv 75)
set_tests_properties(golden.survey_vs.check PROPERTIES LABELS golden FIXTURES_REQUIRED sv_vs)

# CLI: help lists every option; bad input gives file:line and a non-zero exit
add_test(NAME cli.survey_help COMMAND ${bn_sv_cli} survey --help)
set_tests_properties(cli.survey_help PROPERTIES LABELS cli PASS_REGULAR_EXPRESSION
  "--plan PLAN.csv.*-o, --output.*--tie-on MD,INC,AZI,TVD,N,E.*--vs-azimuth DEG.*--units m\\|ft.*--plan-units m\\|ft")
foreach(bad "missing_column|2|no column 'azi_deg'"
            "md_not_increasing|5|measured depth 10 does not increase"
            "not_a_number|4|column 2: 'x' is not a finite number"
            "inclination_range|3|inclination 190 deg outside"
            "reversal|3|the direction reverses")
  string(REPLACE "|" ";" parts "${bad}")
  list(GET parts 0 file)
  list(GET parts 1 line)
  list(GET parts 2 msg)
  add_test(NAME cli.survey_bad_${file} COMMAND ${bn_sv_cli} survey --plan ${bn_sv_exp}/bad_${file}.csv
           -o ${bn_sv_out}/bad_${file}.csv)
  set_tests_properties(cli.survey_bad_${file} PROPERTIES LABELS cli WILL_FAIL TRUE)
  # the message "file:line: reason", checked by a CMake script running the same command
  add_test(NAME cli.survey_bad_${file}_message COMMAND ${CMAKE_COMMAND}
           -DCMD=${bn_sv_cli} -DPLAN=${bn_sv_exp}/bad_${file}.csv
           "-DWANT=bad_${file}.csv:${line}: ${msg}"
           -P ${CMAKE_CURRENT_SOURCE_DIR}/golden/survey/expect_error.cmake.txt)
  set_tests_properties(cli.survey_bad_${file}_message PROPERTIES LABELS cli)
endforeach()
add_test(NAME cli.survey_no_file COMMAND ${bn_sv_cli} survey --plan ${bn_sv_out}/does_not_exist.csv)
set_tests_properties(cli.survey_no_file PROPERTIES LABELS cli WILL_FAIL TRUE)
add_test(NAME cli.survey_bad_units COMMAND ${bn_sv_cli} survey --plan ${bn_sv_data}/iscwsa_1.csv --units yd)
set_tests_properties(cli.survey_bad_units PROPERTIES LABELS cli WILL_FAIL TRUE)

# `cmake --build BUILD --target survey_golden` rewrites the expected listings
add_custom_target(survey_golden
  COMMAND borenav_cli survey --plan ${bn_sv_data}/iscwsa_1.csv -o ${bn_sv_exp}/iscwsa_1.csv
  COMMAND borenav_cli survey --plan ${bn_sv_data}/iscwsa_2.csv -o ${bn_sv_exp}/iscwsa_2.csv
  COMMAND borenav_cli survey --plan ${bn_sv_data}/iscwsa_3.csv -o ${bn_sv_exp}/iscwsa_3.csv
  COMMAND borenav_cli survey --plan ${bn_sv_data}/iscwsa_2.csv --plan-units ft --units ft
          -o ${bn_sv_exp}/iscwsa_2_ft.csv
  COMMENT "regenerating tests/golden/survey/*.csv (review the diff before committing)"
  VERBATIM)
