zt_add_test(core_test SOURCES error_test.cpp rng_test.cpp arena_image_test.cpp lens_test.cpp
            geometry_test.cpp LIBS zt_core)
