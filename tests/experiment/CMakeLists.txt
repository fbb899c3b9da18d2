zt_add_test(camera_check_test SOURCES camera_check_test.cpp LIBS zt_experiment zt_description LABELS gl)
