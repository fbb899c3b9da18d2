# Each python/tests/test_*.py is one CTest case (label python), run by Debian's interpreter with the
# package on PYTHONPATH and the built binary as $ZUMOTWIN_BIN.
file(GLOB zt_python_tests CONFIGURE_DEPENDS ${ZUMOTWIN_SOURCE_ROOT}/python/tests/test_*.py)
foreach(test_file ${zt_python_tests})
  get_filename_component(test_name ${test_file} NAME_WE)
  add_test(NAME python.${test_name}
           COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider ${test_file}
           WORKING_DIRECTORY ${ZUMOTWIN_SOURCE_ROOT})
  set_tests_properties(python.${test_name} PROPERTIES LABELS python
    ENVIRONMENT "PYTHONPATH=${ZUMOTWIN_SOURCE_ROOT}/python;ZUMOTWIN_BIN=$<TARGET_FILE:zumotwin>")
endforeach()
