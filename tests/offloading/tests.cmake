# The reference job's pieces (issue 14): hawser pretension and fender preload at the initial
# geometry, Curve::inverse, the refusals of a fender inside a hull and of a line through a
# hull, the relative_motion keys; and the coarse offloading case's calm statics (the moored,
# connected system relaxed to rest: line tensions against the elastic catenary, the carrier's
# hawser pull against its fender reactions).
abreast_test(test_offloading unit ${CMAKE_CURRENT_LIST_DIR}/test_offloading_unit.cpp DEPS abreast_study abreast_mbd abreast_io)
abreast_test(test_offloading_statics validation ${CMAKE_CURRENT_LIST_DIR}/test_offloading_statics.cpp DEPS abreast_study abreast_io)
# The reference case in a small regular wave against the coupled frequency-domain RAO with the
# connections linearised (study/linearise.hpp).
abreast_test(test_offloading_linearity validation ${CMAKE_CURRENT_LIST_DIR}/test_offloading_linearity.cpp DEPS abreast_study abreast_io)
# "Done when" 3, second half: statistics over 10 seeds of the coarse case scatter as the
# sampling error of each run says (study/equilibrium relaxed once and reused).
abreast_test(test_offloading_seeds validation ${CMAKE_CURRENT_LIST_DIR}/test_offloading_seeds.cpp DEPS abreast_study abreast_io)
# Beam seas ("Done when" 4): the arm-to-arm hinge loads against the relative yaw and the arm statics.
abreast_test(test_offloading_beam_seas validation ${CMAKE_CURRENT_LIST_DIR}/test_offloading_beam_seas.cpp DEPS abreast_study abreast_io)
