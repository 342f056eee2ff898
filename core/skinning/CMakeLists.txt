aura_library(aura_skinning SOURCES skin_weights.cc linear_blend.cc DEPS aura_skeleton)
