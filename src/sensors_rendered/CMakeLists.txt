# sensors_rendered/: the rendered Pixy and the live-world-to-render-scene conversion, apart from
# sensors/ so that only what renders links OSMesa (through zt_render).
add_library(zt_sensors_rendered rendered_pixy.cpp render_scene.cpp)
target_link_libraries(zt_sensors_rendered PUBLIC zt_sensors zt_render zt_physics)
