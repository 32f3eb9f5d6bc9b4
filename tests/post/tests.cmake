# Post-processing (src/post, issue 14): rainflow against ASTM E1049-85's example, T-N fatigue
# against closed forms, statistics and the Rayleigh MPM on synthetic Gaussian records, the
# sampling error of the mean and std on AR(1) and narrow-band Gaussian records.
abreast_test(test_post validation ${CMAKE_CURRENT_LIST_DIR}/test_rainflow.cpp
  ${CMAKE_CURRENT_LIST_DIR}/test_fatigue.cpp ${CMAKE_CURRENT_LIST_DIR}/test_statistics.cpp
  ${CMAKE_CURRENT_LIST_DIR}/test_sampling_error.cpp
  DEPS abreast_post abreast_waves)
# The answers of a run (study/run_answers): window, statistics, fatigue keys, RUN.nc's table.
abreast_test(test_run_answers validation ${CMAKE_CURRENT_LIST_DIR}/test_run_answers.cpp DEPS abreast_study abreast_io)
add_dependencies(test_run_answers abreast)
# `abreast report` rendered in headless Chromium (Debian's chromium, scripts/setup.sh): skipped,
# saying so, when chromium is missing; label `chromium` beside `validation`.
find_program(ABREAST_CHROMIUM_EXECUTABLE NAMES chromium chromium-browser)
add_executable(test_report ${CMAKE_CURRENT_LIST_DIR}/test_report.cpp)
target_compile_options(test_report PRIVATE ${ABREAST_WARNINGS})
target_include_directories(test_report PRIVATE ${CMAKE_SOURCE_DIR}/tests)
target_compile_definitions(test_report PRIVATE ABREAST_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  ABREAST_BINARY="$<TARGET_FILE:abreast>")
if(ABREAST_CHROMIUM_EXECUTABLE)
  target_compile_definitions(test_report PRIVATE ABREAST_CHROMIUM="${ABREAST_CHROMIUM_EXECUTABLE}")
endif()
target_link_libraries(test_report PRIVATE GTest::gtest GTest::gtest_main)
add_dependencies(test_report abreast)
# One ctest entry for the executable (gtest_discover_tests takes one label only): labels
# validation and chromium; GTEST_SKIP (no chromium) shows as ctest's "Skipped" with its message.
add_test(NAME CliReport.HeadlessChromium COMMAND test_report)
set_tests_properties(CliReport.HeadlessChromium PROPERTIES LABELS "validation;chromium"
  SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]")
