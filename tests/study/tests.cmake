# Studies as library calls (src/study): the summary of a frequency sweep (symmetry planes,
# lids per body, unknowns, how it ended), the options' validation, the progress callback's
# contract, the simulation summary against the recorded histories, the summary attributes
# of the NetCDF files; and the CLI's --json and progress output (pipe and terminal).
abreast_test(test_study unit
  ${CMAKE_CURRENT_LIST_DIR}/test_study.cpp
  ${CMAKE_CURRENT_LIST_DIR}/test_study_cli.cpp
  DEPS abreast_study GTest::gmock)
add_dependencies(test_study abreast)

# Checkpointed and resumed simulations (issue 11, "Long runs"): bit for bit the unbroken
# run's record; killed runs leave whole checkpoints and no output; refusals.
abreast_test(test_checkpoint unit ${CMAKE_CURRENT_LIST_DIR}/test_checkpoint.cpp DEPS abreast_study GTest::gmock)
add_dependencies(test_checkpoint abreast)
# The same for a floating barge in irregular waves (radiation memory by convolution and by
# state space, viscous damping, wave gauges) on the database the timedomain fixture writes
# (tests/timedomain/tests.cmake: TimeDomain.SolveDatabases, included after this folder).
add_executable(test_checkpoint_floating ${CMAKE_CURRENT_LIST_DIR}/test_checkpoint_floating.cpp)
target_compile_options(test_checkpoint_floating PRIVATE ${ABREAST_WARNINGS})
target_include_directories(test_checkpoint_floating PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/tests)
target_compile_definitions(test_checkpoint_floating PRIVATE
  ABREAST_TD_DATABASES="${CMAKE_CURRENT_BINARY_DIR}/timedomain_databases"
  ABREAST_BINARY="$<TARGET_FILE:abreast>" ABREAST_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(test_checkpoint_floating PRIVATE abreast_study GTest::gmock GTest::gtest GTest::gtest_main)
add_dependencies(test_checkpoint_floating abreast)
gtest_discover_tests(test_checkpoint_floating PROPERTIES LABELS validation FIXTURES_REQUIRED timedomain_databases
  DISCOVERY_TIMEOUT 60)

# Runs of a scenario file (issue 14, the reference job: src/study/scenario_runs.hpp): --set
# overrides, the hydrodynamic database built from `hydrodynamics.case` or reused, sweeps and
# their table, resumed.
abreast_test(test_scenario_runs unit ${CMAKE_CURRENT_LIST_DIR}/test_scenario_runs.cpp DEPS abreast_study GTest::gmock)
add_dependencies(test_scenario_runs abreast)
