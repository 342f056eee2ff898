aura_library(aura_retarget
  SOURCES foot_contact.cc session_options.cc penetration_guard.cc retarget_session.cc
          batch_retarget.cc
  DEPS aura_collision aura_ik aura_character aura_metrics aura_motion aura_body TBB::tbb absl::status
       absl::statusor absl::strings)
