zt_add_test(control_test SOURCES constant_test.cpp scripted_test.cpp wander_test.cpp
                          no_heap_test.cpp LIBS zt_control)
