zt_add_test(skirt_test SOURCES skirt_geometry_test.cpp skirt_loader_test.cpp LIBS zt_description zt_skirt)
zt_add_test(skirt_bench_test SOURCES skirt_bench_test.cpp LIBS zt_tools LABELS scenario gl)
target_compile_definitions(skirt_bench_test PRIVATE ZUMOTWIN_EXE="$<TARGET_FILE:zumotwin>")
add_dependencies(skirt_bench_test zumotwin)
