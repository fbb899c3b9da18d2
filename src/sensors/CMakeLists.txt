# sensors/: the sensing parts without the renderer; the rendered Pixy is sensors_rendered/.
add_library(zt_sensors proximity.cpp phototransistor.cpp pixy.cpp pixy_geometry.cpp pixy_feed.cpp
                       robot_solid.cpp camera_factory.cpp)
target_link_libraries(zt_sensors PUBLIC zt_physics zt_vision zt_description zt_core)
