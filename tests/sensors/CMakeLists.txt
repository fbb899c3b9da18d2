zt_add_test(sensors_test SOURCES proximity_test.cpp LIBS zt_sensors)
target_include_directories(sensors_test PRIVATE ${ZUMOTWIN_SOURCE_ROOT}/tests)
