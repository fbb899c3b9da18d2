add_library(zt_core rng.cpp error.cpp paths.cpp pose.cpp image.cpp arena_image.cpp lens.cpp
            geometry.cpp)
target_include_directories(zt_core PUBLIC ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(zt_core PUBLIC Eigen3::Eigen)
target_compile_definitions(zt_core PRIVATE ZUMOTWIN_SOURCE_ROOT="${ZUMOTWIN_SOURCE_ROOT}")
