# The aura mesh area (paper section 4). TetGen is run as a program (tetgen_runner), never
# linked, so nothing else here needs it.
aura_library(aura_aura
  SOURCES aura_mesh.cc aura_options.cc tetgen_runner.cc template_aura.cc tet_fem.cc
          arap_fit.cc aura_weights.cc pose_sampler.cc body_parts.cc crease_layer.cc
          skin_face_tets.cc aura_prune.cc tet_untangle.cc
  DEPS aura_geometry aura_skinning aura_body TBB::tbb Ceres::ceres absl::status absl::statusor)
