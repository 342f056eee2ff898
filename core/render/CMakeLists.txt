# Preview renderer: a small CPU rasteriser that writes PNG pictures of meshes (bodies, auras),
# so a person can look at what the geometry code produced. libpng is needed only here.
find_package(PNG REQUIRED)
aura_library(aura_render
  SOURCES camera.cc rasterizer.cc png_io.cc render.cc
  DEPS aura_skinning aura_skeleton PNG::PNG absl::status absl::statusor)
