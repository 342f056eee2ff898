// The built-in template body, its template aura and the aura of every built-in cast character,
// built once per test binary (several seconds) and shared read-only by the integration tests.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/aura/arap_fit.h"
#include "core/aura/aura_weights.h"
#include "core/aura/template_aura.h"
#include "core/body/body_model.h"

namespace aura::testing {

struct FittedMember {
  BodyShape shape;
  Body body;
  AuraMesh aura;      // template T, parts and distances; V fitted, weights recomputed
  ArapReport fit;
  std::string error;  // Fit's message, "" on success
  double min_dihedral_deg = 0;
  // Pairs of skin triangles that cross (FindSelfIntersections): a body-model defect that no
  // aura can survive (a tet between two crossing sheets must invert), checked first.
  int skin_self_intersections = 0;
};

struct BodyAuraFixture {
  std::string error;  // why the template aura could not be built ("" if it was)
  std::unique_ptr<BodyModel> model;
  AuraMesh aura;  // the template aura, skinning attached
  AuraBuildReport report;
  AuraWeightsReport weights_report;
  double build_seconds = 0;  // BuildTemplateAura + AttachAuraSkinning
  std::unique_ptr<ArapFitter> fitter;
  std::vector<FittedMember> members;  // BuiltInCast() order, all six
};

// Built on the first call (prints the figures), then the same object.
const BodyAuraFixture& SharedBodyAura();

}  // namespace aura::testing
