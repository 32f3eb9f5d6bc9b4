# Post-processing (src/post, issue 14): rainflow against ASTM E1049-85's example, T-N fatigue
# against closed forms, statistics and the Rayleigh MPM on synthetic Gaussian records.
abreast_test(test_post validation ${CMAKE_CURRENT_LIST_DIR}/test_rainflow.cpp
  ${CMAKE_CURRENT_LIST_DIR}/test_fatigue.cpp ${CMAKE_CURRENT_LIST_DIR}/test_statistics.cpp
  DEPS abreast_post abreast_waves)
# The answers of a run (study/run_answers): window, statistics, fatigue keys, RUN.nc's table.
abreast_test(test_run_answers validation ${CMAKE_CURRENT_LIST_DIR}/test_run_answers.cpp DEPS abreast_study abreast_io)
add_dependencies(test_run_answers abreast)
