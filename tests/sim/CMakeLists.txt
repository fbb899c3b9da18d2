zt_add_test(sim_test SOURCES tracked_robot_test.cpp placement_test.cpp field_readings_test.cpp goal_metric_test.cpp
            stuck_test.cpp reposition_test.cpp pixy_readings_test.cpp
            proximity_readings_test.cpp fidelity_test.cpp escape_test.cpp
            lifted_pucks_test.cpp LIBS zt_sim zt_description)
target_include_directories(sim_test PRIVATE ${ZUMOTWIN_SOURCE_ROOT}/tests)
