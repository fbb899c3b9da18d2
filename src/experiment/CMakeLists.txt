add_library(zt_experiment trial.cpp bench.cpp runner.cpp aggregate.cpp stats.cpp files.cpp report.cpp
  camera_check.cpp skirt_bench.cpp kinematic.cpp)
target_link_libraries(zt_experiment PUBLIC zt_sim zt_description zt_skirt
                                    PRIVATE zt_render nlohmann_json::nlohmann_json)
