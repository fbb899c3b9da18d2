cmake_minimum_required(VERSION 3.25)
project(zumotwin VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(ZUMOTWIN_WERROR "Treat warnings as errors (CI sets this)" OFF)
option(ZUMOTWIN_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(ZUMOTWIN_TESTS "Build the GoogleTest suite" ON)
option(ZUMOTWIN_FUZZ "Build the libFuzzer targets in fuzz/ (clang; ASan + UBSan; scripts/fuzz.sh)" OFF)

# Reproducible floating point: no fused multiply-add contraction, so the same source gives the same
# bits whatever the optimiser decides (docs: architecture.md, "Habits").
add_compile_options(-Wall -Wextra -Wpedantic -ffp-contract=off)
if(ZUMOTWIN_WERROR)
  add_compile_options(-Werror)
endif()
if(ZUMOTWIN_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(ZUMOTWIN_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "ZUMOTWIN_FUZZ needs clang (libFuzzer): CXX=clang++ (scripts/fuzz.sh)")
  endif()
  # Coverage for libFuzzer in every library, not only in the targets; -fsanitize=fuzzer links it.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

include(cmake/Dependencies.cmake)

# Where the project's data lives, so tests and the CLI find urdf/, models/ and worlds/ from any cwd.
set(ZUMOTWIN_SOURCE_ROOT "${CMAKE_CURRENT_SOURCE_DIR}")

# One library per src/ folder; dependencies only point down the list.
foreach(dir core skirt control vision description physics render sensors sensors_rendered sim experiment tools cli)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/src/${dir}/CMakeLists.txt)
    add_subdirectory(src/${dir})
  endif()
endforeach()

if(ZUMOTWIN_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(ZUMOTWIN_TESTS OR ZUMOTWIN_FUZZ)
  add_subdirectory(fuzz)
endif()
