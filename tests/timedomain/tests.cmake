# Time-domain hydrodynamics (src/timedomain): retardation kernels, Ogilvie's A∞, direct
# convolution and state space against a kernel known in closed form (unit), and against the
# BEM's own ω = ∞ result for a floating hemisphere (validation).
abreast_test(test_timedomain unit
  ${CMAKE_CURRENT_LIST_DIR}/test_kernels.cpp
  ${CMAKE_CURRENT_LIST_DIR}/test_memory.cpp
  ${CMAKE_CURRENT_LIST_DIR}/test_wave_sums.cpp
  ${CMAKE_CURRENT_LIST_DIR}/../mbd/alloc_counter.cpp
  DEPS abreast_timedomain)
abreast_test(test_timedomain_bem validation
  ${CMAKE_CURRENT_LIST_DIR}/test_kernels_bem.cpp
  DEPS abreast_timedomain abreast_bem)

# Floating bodies in the time domain (src/timedomain/floating, issue 11): the fixture writes
# the frequency-domain databases with `abreast solve` (tests/timedomain/data), the tests run
# scenarios on them through the library and compare with the database's own RAOs.
set(ABREAST_TD_DATABASES ${CMAKE_CURRENT_BINARY_DIR}/timedomain_databases)
add_test(NAME TimeDomain.SolveDatabases
  COMMAND ${CMAKE_COMMAND} -DABREAST=$<TARGET_FILE:abreast> -DSRC=${CMAKE_CURRENT_LIST_DIR}/data
          -DOUT=${ABREAST_TD_DATABASES} -P ${CMAKE_CURRENT_LIST_DIR}/solve_databases.cmake)
set_tests_properties(TimeDomain.SolveDatabases PROPERTIES FIXTURES_SETUP timedomain_databases LABELS validation)
add_executable(test_floating ${CMAKE_CURRENT_LIST_DIR}/test_floating.cpp)
target_compile_options(test_floating PRIVATE ${ABREAST_WARNINGS})
target_include_directories(test_floating PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/tests)
target_compile_definitions(test_floating PRIVATE ABREAST_TD_DATABASES="${ABREAST_TD_DATABASES}"
  ABREAST_BINARY="$<TARGET_FILE:abreast>" ABREAST_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(test_floating PRIVATE abreast_io abreast_timedomain GTest::gtest GTest::gtest_main)
add_dependencies(test_floating abreast)
gtest_discover_tests(test_floating PROPERTIES LABELS validation FIXTURES_REQUIRED timedomain_databases
  DISCOVERY_TIMEOUT 60)
abreast_test(test_floating_unit unit
  ${CMAKE_CURRENT_LIST_DIR}/test_floating_unit.cpp
  DEPS abreast_timedomain)
# The README's floating example runs end to end (solve, then simulate) and writes the
# floating-body variables.
add_test(NAME Examples.FloatingBargeRuns
  COMMAND ${CMAKE_COMMAND} -DABREAST=$<TARGET_FILE:abreast> -DEXAMPLES=${CMAKE_CURRENT_SOURCE_DIR}/examples
          -DOUT=${CMAKE_CURRENT_BINARY_DIR}/example_floating -P ${CMAKE_CURRENT_LIST_DIR}/run_floating_example.cmake)
set_tests_properties(Examples.FloatingBargeRuns PROPERTIES LABELS validation)
# `abreast plot` on simulation files (src/cli/plot.cpp): a short run on the fixture's td_barge.nc.
add_executable(test_plot_simulation ${CMAKE_CURRENT_LIST_DIR}/test_plot_simulation.cpp)
target_compile_options(test_plot_simulation PRIVATE ${ABREAST_WARNINGS})
target_include_directories(test_plot_simulation PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/tests)
target_compile_definitions(test_plot_simulation PRIVATE ABREAST_TD_DATABASES="${ABREAST_TD_DATABASES}"
  ABREAST_BINARY="$<TARGET_FILE:abreast>")
target_link_libraries(test_plot_simulation PRIVATE GTest::gmock GTest::gtest GTest::gtest_main)
add_dependencies(test_plot_simulation abreast)
gtest_discover_tests(test_plot_simulation PROPERTIES LABELS validation FIXTURES_REQUIRED timedomain_databases
  DISCOVERY_TIMEOUT 60)

# The remaining "Done when" tests of issue 11 on the fixture's databases: free decay against
# the frequency-domain natural periods, irregular seas against `abreast stats`, passivity and
# energy, the pair's coupling against the 12×12 frequency-domain solution, bad input (the
# built binary), and a run resumed from a copy of its data.
foreach(t decay irregular energy coupling bad_input restart mooring transfer)
  add_executable(test_floating_${t} ${CMAKE_CURRENT_LIST_DIR}/test_floating_${t}.cpp)
  target_compile_options(test_floating_${t} PRIVATE ${ABREAST_WARNINGS})
  target_include_directories(test_floating_${t} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  target_compile_definitions(test_floating_${t} PRIVATE ABREAST_TD_DATABASES="${ABREAST_TD_DATABASES}"
    ABREAST_BINARY="$<TARGET_FILE:abreast>" ABREAST_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
  target_link_libraries(test_floating_${t} PRIVATE abreast_io abreast_timedomain GTest::gtest GTest::gtest_main)
  add_dependencies(test_floating_${t} abreast)
  gtest_discover_tests(test_floating_${t} PROPERTIES LABELS validation FIXTURES_REQUIRED timedomain_databases
    DISCOVERY_TIMEOUT 60)
endforeach()

# The stability along the transfer in the run's file (issue 14): identity with run_stability
# through RUN.nc, and none without loading.
add_executable(test_floating_run_stability ${CMAKE_CURRENT_LIST_DIR}/test_floating_run_stability.cpp)
target_compile_options(test_floating_run_stability PRIVATE ${ABREAST_WARNINGS})
target_include_directories(test_floating_run_stability PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/tests)
target_compile_definitions(test_floating_run_stability PRIVATE ABREAST_TD_DATABASES="${ABREAST_TD_DATABASES}")
target_link_libraries(test_floating_run_stability PRIVATE abreast_study abreast_io abreast_timedomain GTest::gtest GTest::gtest_main)
gtest_discover_tests(test_floating_run_stability PROPERTIES LABELS validation FIXTURES_REQUIRED timedomain_databases
  DISCOVERY_TIMEOUT 60)
