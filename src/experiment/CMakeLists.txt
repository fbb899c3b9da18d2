# experiment/: the main path only: trials, the runner, aggregate and reports.
add_library(zt_experiment trial.cpp lshape.cpp runner.cpp aggregate.cpp stats.cpp files.cpp report.cpp)
target_link_libraries(zt_experiment PUBLIC zt_sim zt_description zt_control zt_core
                                    PRIVATE nlohmann_json::nlohmann_json)
