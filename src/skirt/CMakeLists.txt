# skirt/: parametric skirt geometry (outline, band and plate meshes, convex collision pieces, OBJ
# text). Pure geometry on Eigen; no file reading (description/skirt_loader reads SKIRT.yaml).
add_library(zt_skirt skirt.cpp obj.cpp)
target_link_libraries(zt_skirt PUBLIC zt_core Eigen3::Eigen)
