# tools/: the instruments beside the main path (bench, camera-check, kinematic, skirt bench, teach,
# field maker). Nothing in experiment/ or below includes them.
add_library(zt_tools bench.cpp camera_check.cpp kinematic.cpp skirt_bench.cpp teach.cpp field.cpp)
target_link_libraries(zt_tools
  PUBLIC zt_experiment zt_sim zt_sensors zt_sensors_rendered zt_render zt_vision zt_control zt_description zt_skirt
         zt_core)
