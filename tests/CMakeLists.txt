include(GoogleTest)

# zt_add_test(<name> SOURCES ... LIBS ... [LABELS ...]): one GoogleTest executable, each TEST a CTest
# case, run from the source root so relative paths like worlds/line.yaml resolve as for a user.
function(zt_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_FUNCTION_LIST_DIR})  # support/
  target_compile_definitions(${name} PRIVATE ZT_TEST_DATA="${ZUMOTWIN_SOURCE_ROOT}/tests/data"
                                             ZT_SOURCE_ROOT="${ZUMOTWIN_SOURCE_ROOT}")
  if(NOT ARG_LABELS)
    set(ARG_LABELS unit)
  endif()
  gtest_discover_tests(${name} WORKING_DIRECTORY ${ZUMOTWIN_SOURCE_ROOT}
                       PROPERTIES LABELS "${ARG_LABELS}" DISCOVERY_TIMEOUT 60)
endfunction()

foreach(dir core skirt control vision description field physics render sensors sim experiment scenarios)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
