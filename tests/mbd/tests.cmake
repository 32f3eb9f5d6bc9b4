abreast_test(test_mbd unit ${CMAKE_CURRENT_LIST_DIR}/test_mbd.cpp ${CMAKE_CURRENT_LIST_DIR}/alloc_counter.cpp DEPS abreast_mbd abreast_io)
abreast_test(test_mbd_validation validation ${CMAKE_CURRENT_LIST_DIR}/test_mbd_validation.cpp DEPS abreast_mbd)
# The force-element interface (an element defined outside the engine, the type registry),
# the energy/power budget and its output, body-frame anchors, the linear element.
abreast_test(test_mbd_forces unit ${CMAKE_CURRENT_LIST_DIR}/test_mbd_forces.cpp ${CMAKE_CURRENT_LIST_DIR}/alloc_counter.cpp DEPS abreast_mbd abreast_io)
abreast_test(test_active_set unit ${CMAKE_CURRENT_LIST_DIR}/test_active_set.cpp DEPS abreast_mbd)
