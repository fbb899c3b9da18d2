# description/: URDF (urdfdom), meshes (assimp), world files (yaml-cpp) and field images (libpng) ->
# plain Def structs. The four parsers are private: no public header includes them.
add_library(zt_description
  body_description.cpp
  experiment_loader.cpp
  skirt_loader.cpp
  key_registry.cpp
  mesh.cpp
  png_file.cpp
  shape_loader.cpp
  signature_file.cpp
  urdf_loader.cpp
  world_loader.cpp
  profile.cpp
  yaml_file.cpp)
# control/params.hpp and vision/signature.hpp (plain structs) are reached through zt_core's include directory, src/.
target_link_libraries(zt_description
  PUBLIC zt_core zt_skirt
  PRIVATE urdfdom::urdfdom_model assimp::assimp yaml-cpp PNG::PNG)
