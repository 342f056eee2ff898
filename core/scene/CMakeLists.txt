# Test scenes: contact-rich two-person source clips (a shoulder rub, a hug, a handshake, a
# punch, after the paper's experiments in section 7) authored on the built-in characters with
# the engine's own IK.
aura_library(aura_scene
  SOURCES scene_kind.cc scene_script.cc hand_regions.cc partner_surface.cc scene_poses.cc
          contact_check.cc scene_plan.cc scene_author.cc scene_output.cc
  DEPS aura_retarget aura_ik aura_collision aura_character aura_motion aura_geometry aura_body
       TBB::tbb nlohmann_json::nlohmann_json absl::status absl::statusor absl::strings)
