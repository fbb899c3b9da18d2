# The instruments of src/tools/, one test file each.
zt_add_test(tools_test SOURCES field_test.cpp kinematic_test.cpp LIBS zt_tools zt_description)
zt_add_test(camera_check_test SOURCES camera_check_test.cpp LIBS zt_tools zt_description LABELS gl)
zt_add_test(teach_test SOURCES teach_test.cpp LIBS zt_tools zt_render zt_description zt_vision
            LABELS gl)
zt_add_test(skirt_bench_test SOURCES skirt_bench_test.cpp LIBS zt_tools LABELS scenario gl)
target_compile_definitions(skirt_bench_test PRIVATE ZUMOTWIN_EXE="$<TARGET_FILE:zumotwin>")
add_dependencies(skirt_bench_test zumotwin)
