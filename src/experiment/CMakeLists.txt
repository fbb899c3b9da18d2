add_library(zt_experiment trial.cpp bench.cpp skirt_bench.cpp)
target_link_libraries(zt_experiment PUBLIC zt_sim zt_description zt_skirt PRIVATE zt_render PRIVATE nlohmann_json::nlohmann_json)
