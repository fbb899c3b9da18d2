zt_add_test(render_gl_test SOURCES renderer_test.cpp teach_test.cpp LIBS zt_render zt_description zt_vision
            LABELS gl)
zt_add_test(render_test SOURCES lens_warp_test.cpp annotate_test.cpp LIBS zt_render)
