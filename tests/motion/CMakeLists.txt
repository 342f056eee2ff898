aura_test(motion_test
  SOURCES test_skeletons.cc bvh_test.cc bvh_joint_mapping_test.cc bone_direction_retarget_test.cc
          real_clips_test.cc joint_position_fit_test.cc canonical_clip_test.cc position_clip_test.cc
  DEPS aura_motion)
