# Ship stability (src/stability, issue 13): closed-hull hydrostatics at any attitude, GZ and
# equilibrium against closed forms (box, cube, circular cylinder).
abreast_test(test_stability unit ${CMAKE_CURRENT_LIST_DIR}/test_hull.cpp ${CMAKE_CURRENT_LIST_DIR}/test_loading.cpp
  ${CMAKE_CURRENT_LIST_DIR}/test_transfer.cpp
  DEPS abreast_stability)
abreast_test(test_stability_cli unit ${CMAKE_CURRENT_LIST_DIR}/test_stability_cli.cpp DEPS abreast_core)
add_dependencies(test_stability_cli abreast)
