# Every third-party library is found here once; each is then linked by exactly one src/ folder
# (Bullet: physics; urdfdom, assimp, yaml-cpp, libpng: description, which reads every input file; OSMesa:
# render; CLI11: cli; nlohmann-json: experiment, which writes the outputs). Tests may use any.
# Traps are in docs/engineering-notes.md §2.
find_package(PkgConfig REQUIRED)

# Bullet, float precision (btScalar = float). Module mode (CMake's FindBullet) gives absolute paths;
# CONFIG mode gives relative ones. The float64 libraries are never linked, so precisions never mix.
find_package(Bullet REQUIRED)
add_library(zumotwin_bullet INTERFACE)
target_include_directories(zumotwin_bullet SYSTEM INTERFACE ${BULLET_INCLUDE_DIRS})
target_link_libraries(zumotwin_bullet INTERFACE ${BULLET_LIBRARIES})

find_package(urdfdom REQUIRED)          # no version: Debian ships no config-version file
find_package(console_bridge REQUIRED)   # urdfdom's logger; description/ collects its messages
find_package(assimp REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(PNG REQUIRED)

# OSMesa: off-screen GL for the Pixy renderer (render/, sensors issue). Found now so a missing
# package fails at configure time. Never link libGL (glvnd) into the same target.
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)

if(ZUMOTWIN_TESTS)
  find_package(GTest REQUIRED)
endif()
