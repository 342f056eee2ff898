# Run-time collision stage (paper section 5.1-5.2): posing, broad phase on bounding cylinders,
# narrow phase on per-part tet AABB trees, interaction points and their eq. (10) weights.
aura_library(aura_collision
  SOURCES collision_model.cc posed_character.cc broad_phase.cc narrow_phase.cc
          interaction_points.cc
  DEPS aura_character aura_aura aura_geometry aura_skinning TBB::tbb)
# Eigen's allocation checks compiled into our hot path, so the tests can forbid Eigen heap
# allocations during a frame (Eigen::internal::set_is_malloc_allowed(false), as Ceres's
# TinySolver test does). Only adds a flag test to Eigen's allocator: no cost otherwise.
target_compile_definitions(aura_collision PRIVATE EIGEN_RUNTIME_NO_MALLOC)
