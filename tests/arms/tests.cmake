# Marine loading arms (src/mbd/loading_arm.hpp, src/io/scenario_arms.hpp; docs/loading_arms.md):
# inverse kinematics, the hand statics reference and the simulated joint loads against it,
# the operating envelope's time beyond limits against a harmonic motion's closed form, and
# the `loading_arms` section's messages.
abreast_test(test_loading_arm unit ${CMAKE_CURRENT_LIST_DIR}/test_loading_arm.cpp DEPS abreast_study GTest::gmock)
add_dependencies(test_loading_arm abreast)
