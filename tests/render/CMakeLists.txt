zt_add_test(render_gl_test SOURCES renderer_test.cpp fisheye_direct_test.cpp LIBS zt_render zt_description zt_vision
            LABELS gl)
zt_add_test(render_test SOURCES lens_warp_test.cpp annotate_test.cpp lod_test.cpp LIBS zt_render)
zt_add_test(render_cli_test SOURCES render_cli_test.cpp LIBS zt_description LABELS gl)
target_compile_definitions(render_cli_test PRIVATE ZUMOTWIN_EXE="$<TARGET_FILE:zumotwin>")
add_dependencies(render_cli_test zumotwin)
