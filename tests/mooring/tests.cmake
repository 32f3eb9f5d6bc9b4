# Mooring lines (src/mooring, issue 12): the elastic catenary with seabed contact (Jonkman 2007),
# and the ANCF cable dynamics against closed forms.
abreast_test(test_catenary unit ${CMAKE_CURRENT_LIST_DIR}/test_catenary.cpp DEPS abreast_mooring)
# The line step matrix's block-tridiagonal Cholesky against Eigen's dense one.
abreast_test(test_block_tridiagonal unit ${CMAKE_CURRENT_LIST_DIR}/test_block_tridiagonal.cpp DEPS abreast_mooring)
abreast_test(test_mooring_line validation ${CMAKE_CURRENT_LIST_DIR}/test_line_dynamics.cpp
  ${CMAKE_CURRENT_LIST_DIR}/test_line_statics.cpp ${CMAKE_CURRENT_LIST_DIR}/test_line_fairlead.cpp
  ${CMAKE_CURRENT_LIST_DIR}/test_line_state.cpp DEPS abreast_mooring)
# Mooring lines in `abreast simulate` (src/io/scenario_mooring, simulation_output): the example
# through the built command against the library and the catenary, the keys as parsed, a resumed
# run, bad input.
abreast_test(test_mooring_scenario validation ${CMAKE_CURRENT_LIST_DIR}/test_mooring_scenario.cpp
  DEPS abreast_study abreast_io abreast_mooring)
add_dependencies(test_mooring_scenario abreast)
# `abreast plot` of a run with mooring lines (scripts/abreast_plot.py).
abreast_test(test_mooring_plot unit ${CMAKE_CURRENT_LIST_DIR}/test_mooring_plot.cpp DEPS abreast_io)
add_dependencies(test_mooring_plot abreast)
