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
  gtest_discover_tests(${name} WORKING_DIRECTORY ${ZUMOTWIN_SOURCE_ROOT} DISCOVERY_TIMEOUT 60)
  # A `long` test starts first on a fresh machine (CTest has no timings yet), beside the rest.
  set(cost 0)
  if("long" IN_LIST ARG_LABELS)
    set(cost 1000)
  endif()
  # Labels and cost are set by a file included after the discovered tests: passed through
  # gtest_discover_tests' PROPERTIES, a second label reached set_tests_properties as a property
  # name of its own and was lost.
  set(label_file ${CMAKE_CURRENT_BINARY_DIR}/${name}_labels.cmake)
  file(WRITE ${label_file} "if(${name}_TESTS)\n  set_tests_properties(\${${name}_TESTS} "
                           "PROPERTIES LABELS \"${ARG_LABELS}\" COST ${cost})\nendif()\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${label_file})
endfunction()

foreach(dir core skirt control vision description physics render sensors sim experiment tools scenarios python docs slurm)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
