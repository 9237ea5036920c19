# Survey tests (issue 4): the ISCWSA unit test's link and data path, the
# `borenav survey` golden listings and CLI checks.
target_link_libraries(test_survey_iscwsa PRIVATE bn_host)
target_compile_definitions(test_survey_iscwsa PRIVATE BN_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
