zt_add_test(skirt_test SOURCES skirt_geometry_test.cpp skirt_loader_test.cpp LIBS zt_description zt_skirt)
