# description/: URDF (urdfdom), meshes (assimp), world files (yaml-cpp) and field images (libpng) ->
# plain Def structs. The four parsers are private: no public header includes them.
add_library(zt_description
  body_description.cpp
  experiment_loader.cpp
  skirt_loader.cpp
  key_registry.cpp
  keys_arena.cpp
  keys_robots.cpp
  keys_controller.cpp
  keys_pucks.cpp
  keys_trial.cpp
  keys_physics.cpp
  keys_camera.cpp
  mesh.cpp
  png_file.cpp
  shape_loader.cpp
  signature_file.cpp
  unknowns.cpp
  urdf_loader.cpp
  world_loader.cpp
  profile.cpp
  yaml_file.cpp)
# world_description.hpp holds control/params.hpp and vision/signature.hpp structs.
target_link_libraries(zt_description
  PUBLIC zt_core zt_skirt zt_control zt_vision
  PRIVATE urdfdom::urdfdom_model console_bridge::console_bridge assimp::assimp yaml-cpp PNG::PNG)
