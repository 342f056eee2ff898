# Programs.
aura_executable(aura-preview SOURCES body_preview/main.cc DEPS aura_body aura_render CLI11::CLI11)
