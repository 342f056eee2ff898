aura_test(body_test
  SOURCES body_shape_test.cc proportions_test.cc body_model_test.cc template_weights_test.cc
          bend_test.cc narrow_band_test.cc
  DEPS aura_body)
