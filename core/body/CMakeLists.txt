# The parametric built-in body model: shapes, proportions, implicit body, template skin and
# weights, and the BodyModel that makes bodies from it.
aura_library(aura_body
  SOURCES body_shape.cc proportions.cc sdf_primitives.cc implicit_body.cc template_skin.cc narrow_band.cc
          template_weights.cc body_model.cc
  DEPS aura_geometry aura_skinning TBB::tbb)
