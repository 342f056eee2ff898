# Run-time collision stage (paper section 5.1-5.2): posing, broad phase on bounding cylinders,
# narrow phase on per-part tet AABB trees, interaction points and their eq. (10) weights.
aura_library(aura_collision
  SOURCES collision_model.cc posed_character.cc broad_phase.cc narrow_phase.cc
          interaction_points.cc
  DEPS aura_character aura_aura aura_geometry aura_skinning TBB::tbb)
