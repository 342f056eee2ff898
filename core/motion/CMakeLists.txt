# aura_ik for its Levenberg-Marquardt loop (core/ik/lm_solver.h), which the joint-position fit
# runs; the IK depends on nothing here.
aura_library(aura_motion
  SOURCES bvh.cc bvh_write.cc bvh_pose.cc source_skeleton.cc bone_direction_retarget.cc
          source_actor_skeleton.cc capture_layouts.cc position_skeleton.cc joint_position_fit.cc position_clip.cc
          canonical_clip.cc
  DEPS aura_ik aura_skeleton absl::status absl::statusor absl::strings)
