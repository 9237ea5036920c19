# sim_data.cmake: regenerate a dataset's truth from its scenario and compare
# it with the committed truth, every column at 2 units of its printed decimal.
#   cmake -DSIM=borenav -DCMP=truth_compare -DSCN=x.scn -DWANT=x_truth.csv
#         -DOUT=got.csv -P sim_data.cmake
file(REMOVE ${OUT})
execute_process(COMMAND ${SIM} simulate ${SCN} -o ${OUT}.log --truth ${OUT}
                RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "simulate failed (exit ${rc}): ${err}")
endif()
execute_process(COMMAND ${CMP} ${OUT} ${WANT} lat_deg=2e-10 lon_deg=2e-10 h_m=2e-4 east_m=2e-4
                        north_m=2e-4 up_m=2e-4 ve_mps=2e-6 vn_mps=2e-6 vu_mps=2e-6
                        pitch_deg=2e-7 roll_deg=2e-7 azimuth_deg=2e-7 md_m=2e-4 inc_deg=2e-7
                        azi_deg=2e-7 gtf_deg=2e-7 stationary=0
                RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${OUT} differs from the committed ${WANT}")
endif()
