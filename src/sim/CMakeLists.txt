add_library(zt_sim world.cpp placement.cpp goal_metric.cpp)
target_link_libraries(zt_sim PUBLIC zt_physics zt_sensors zt_control zt_description zt_core)
