zt_add_test(scenario_test SOURCES cli_test.cpp trial_test.cpp oc2_line_test.cpp LIBS zt_experiment zt_sim zt_description nlohmann_json::nlohmann_json
            LABELS scenario)
target_compile_definitions(scenario_test PRIVATE ZUMOTWIN_EXE="$<TARGET_FILE:zumotwin>")
add_dependencies(scenario_test zumotwin)
zt_add_test(health_target_test SOURCES health_target_test.cpp LIBS zt_experiment zt_description nlohmann_json::nlohmann_json
            LABELS scenario long)
zt_add_test(golden_test SOURCES golden_test.cpp LIBS zt_experiment zt_description nlohmann_json::nlohmann_json
            LABELS scenario golden)
