aura_test(skinning_test SOURCES skin_weights_test.cc linear_blend_test.cc DEPS aura_skinning)
