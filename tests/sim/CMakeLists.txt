zt_add_test(sim_test SOURCES tracked_robot_test.cpp placement_test.cpp LIBS zt_sim)
