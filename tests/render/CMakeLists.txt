aura_test(render_test SOURCES camera_test.cc render_test.cc DEPS aura_render)
