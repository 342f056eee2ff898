# aura_ik for its Levenberg-Marquardt loop (core/ik/lm_solver.h), which the joint-position fit
# runs; the IK depends on nothing here.
aura_library(aura_motion
  SOURCES bvh.cc bvh_write.cc bvh_pose.cc bvh_joint_mapping.cc bone_direction_retarget.cc
          skeleton_from_bvh.cc capture_layouts.cc skeleton_from_positions.cc joint_position_fit.cc position_clip.cc
          canonical_clip.cc
  DEPS aura_ik aura_skeleton absl::status absl::statusor absl::strings)
