# tests/tools: programs that make test data (not tests themselves).
# gen_ln200: the closed-form LN-200 log generator (data/README.md).
add_executable(gen_ln200 ${CMAKE_CURRENT_LIST_DIR}/gen_ln200.cpp)
target_link_libraries(gen_ln200 PRIVATE bn_host)
target_compile_options(gen_ln200 PRIVATE ${BN_CXX_WARNINGS})
