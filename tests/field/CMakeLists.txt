zt_add_test(field_test SOURCES field_test.cpp shape_loader_test.cpp LIBS zt_tools zt_description)
