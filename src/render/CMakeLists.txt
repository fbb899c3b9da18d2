# render/: the only folder that includes OSMesa/GL. Never link libGL (glvnd) here
# (docs/engineering-notes.md §9). teach.cpp also uses vision/ (teaching a signature from a render).
add_library(zt_render renderer.cpp lens_warp.cpp lod.cpp annotate.cpp teach.cpp)
target_link_libraries(zt_render PUBLIC zt_core zt_description zt_vision PRIVATE PkgConfig::OSMESA)
