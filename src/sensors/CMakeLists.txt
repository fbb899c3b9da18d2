add_library(zt_sensors proximity.cpp phototransistor.cpp pixy.cpp robot_solid.cpp rendered_pixy.cpp)
target_link_libraries(zt_sensors PUBLIC zt_physics zt_render zt_vision zt_core)
