aura_library(aura_retarget
  SOURCES foot_contact.cc session_options.cc retarget_session.cc batch_retarget.cc
  DEPS aura_collision aura_ik aura_character aura_metrics aura_motion aura_body absl::status absl::statusor absl::strings)
