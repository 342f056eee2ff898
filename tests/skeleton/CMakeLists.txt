aura_test(skeleton_test SOURCES skeleton_test.cc DEPS aura_skeleton)
