add_library(zt_sensors proximity.cpp phototransistor.cpp pixy.cpp pixy_geometry.cpp pixy_feed.cpp
                       robot_solid.cpp rendered_pixy.cpp render_scene.cpp)
target_link_libraries(zt_sensors PUBLIC zt_physics zt_render zt_vision zt_description zt_core)
