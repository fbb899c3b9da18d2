add_library(zt_experiment trial.cpp bench.cpp runner.cpp aggregate.cpp stats.cpp files.cpp report.cpp
  camera_check.cpp)
target_link_libraries(zt_experiment PUBLIC zt_sim zt_description PRIVATE nlohmann_json::nlohmann_json)
