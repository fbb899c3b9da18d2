zt_add_test(core_test SOURCES rng_test.cpp LIBS zt_core)
