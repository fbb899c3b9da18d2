zt_add_test(experiment_test SOURCES runner_test.cpp stats_test.cpp experiment_loader_test.cpp report_test.cpp
                                     lshape_test.cpp
            LIBS zt_experiment zt_description zt_core nlohmann_json::nlohmann_json)
target_compile_definitions(experiment_test PRIVATE ZUMOTWIN_EXE="$<TARGET_FILE:zumotwin>")
add_dependencies(experiment_test zumotwin)
zt_add_test(crash_safety_test SOURCES crash_safety_test.cpp LIBS zt_experiment)
target_compile_definitions(crash_safety_test PRIVATE ZUMOTWIN_EXE="$<TARGET_FILE:zumotwin>")
add_dependencies(crash_safety_test zumotwin)
