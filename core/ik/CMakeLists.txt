# Retargeting IK (paper section 6): one Levenberg-Marquardt solve per frame over both
# characters. Depends only on the plain skeleton/skinning structs, not on the character area.
aura_library(aura_ik
  SOURCES direction_set.cc ik_variables.cc normal_equations.cc point_jacobian.cc
          interaction_moments.cc energy_interaction.cc energy_direction.cc energy_position.cc energy_joint_angle.cc
          ik_workspace.cc two_character_ik.cc pose_blend.cc
  DEPS aura_skinning aura_skeleton TBB::tbb)
