# Synthetic, fast: spheres, capsules, stick figures (seconds).
aura_test(aura_test
  SOURCES test_shapes.cc tetgen_runner_test.cc template_aura_test.cc arap_fit_test.cc
          aura_weights_test.cc body_parts_test.cc crease_layer_test.cc aura_prune_test.cc
          tet_untangle_test.cc
  DEPS aura_aura aura_body)
# Integration with the built-in body model and cast: the body and the template aura are built
# once per binary (body_aura_fixture.h), then fitted to every cast character.
aura_test(aura_body_test
  SOURCES body_aura_fixture.cc body_aura_test.cc body_cylinders_test.cc
  DEPS aura_aura aura_body)
