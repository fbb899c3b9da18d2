zt_add_test(sensors_test SOURCES proximity_test.cpp phototransistor_test.cpp LIBS zt_sensors zt_description)
target_include_directories(sensors_test PRIVATE ${ZUMOTWIN_SOURCE_ROOT}/tests)
zt_add_test(pixy_test SOURCES pixy_test.cpp LIBS zt_sensors zt_description)
zt_add_test(rendered_pixy_test SOURCES rendered_pixy_test.cpp LIBS zt_sensors zt_description LABELS gl)
