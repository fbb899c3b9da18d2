# What the Pixy firmware does with a frame: signatures, runs, blobs, blocks. Pure functions on
# images; no third-party library (signature files are read by description/).
add_library(zt_vision signature.cpp blob_assembler.cpp box_merge.cpp ccc.cpp
                      view_flags.cpp)
target_include_directories(zt_vision PUBLIC ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(zt_vision PUBLIC zt_core)
