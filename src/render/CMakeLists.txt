# render/: the only folder that includes OSMesa/GL. Never link libGL (glvnd) here
# (docs/engineering-notes.md §9). annotate.cpp draws vision/ blocks.
add_library(zt_render renderer.cpp gl_resources.cpp scene_meshes.cpp lens_warp.cpp lod.cpp annotate.cpp)
target_link_libraries(zt_render PUBLIC zt_core zt_description zt_vision PRIVATE PkgConfig::OSMESA)
