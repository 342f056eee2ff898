aura_test(character_test SOURCES character_codec_test.cc family_fit_test.cc member_fit_test.cc
  DEPS aura_character aura_io NEEDS_CAST)
