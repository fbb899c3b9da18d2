zt_add_test(control_test SOURCES constant_test.cpp scripted_test.cpp wander_test.cpp
                          no_heap_test.cpp oc2_test.cpp drive_test.cpp LIBS zt_control)
