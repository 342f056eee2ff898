// The parametric body model: an immutable template (skeleton, skin, weights of the average
// man, all from the implicit body of implicit_body.h) and the maps that turn it into the body
// of any BodyShape or any skeleton. Every body made here has the template's triangle list F,
// vertex count and per-vertex skinning weights, so vertex i means the same place on every
// body (what the aura-mesh correspondence needs).
//
// Making a body: every template vertex is carried by the affine maps of the bones it is
// skinned to (template bone -> target bone: rotated onto the target bone's direction,
// stretched by the length ratio along it and by the stature ratio across it), blended with its
// skinning weights; then projected onto the target's own implicit body. The girth of that
// implicit is calibrated with a few secant steps so that enclosed volume x 1010 kg/m^3 is the
// requested mass (within 1%). Finally a few steps of tangential relaxation on the target
// surface pull each vertex toward where the carried (fold-free) mesh's Laplacian puts it
// relative to its neighbours: this unfolds spots where projection bunched vertices (armpits
// and crotch of heavy bodies) and leaves an unfolded mesh where it is.
#pragma once

#include <functional>
#include <string_view>
#include <vector>

#include "core/body/body.h"
#include "core/body/body_shape.h"

namespace aura {

inline constexpr double kBodyDensity = 1010;  // kg / m^3, whole-body average

class BodyModel {
 public:
  using Progress = std::function<void(std::string_view)>;

  // Builds the template from BuiltInCast()'s average_man (deterministic, a few seconds).
  static BodyModel Build(const Progress& progress = {});

  // The body of `shape` (ValidateBodyShape must pass; asserts otherwise): skeleton from
  // SkeletonForShape, height = measured sole-to-crown height (the requested one to ~2 mm),
  // mass = measured volume x kBodyDensity (the requested one to ~1%).
  Body MakeBody(const BodyShape& shape) const;

  // A body whose rest joint positions equal `target`'s exactly (e.g. a motion-capture actor),
  // with breadths, female blend and mass from `girth_from` (its height is ignored: the
  // stature unit is estimated from the skeleton's head-to-ankle height). The target must be
  // in a standing rest pose with the feet below the head; limbs may point anywhere.
  Body MakeBodyForSkeleton(const Skeleton& target, const BodyShape& girth_from) const;

  const Body& Template() const { return template_; }
  const BodyShape& TemplateShape() const { return template_shape_; }

 private:
  BodyModel() = default;
  Body Make(const Skeleton& skeleton, const BodyShape& shape, double stature_unit,
            double sole_y) const;

  BodyShape template_shape_;
  Body template_;
  std::vector<std::vector<int>> neighbours_;  // one-ring of each template vertex
};

// Sole-to-crown height of a skin, metres (max y - min y).
double MeasuredHeight(const TriMesh& skin);

}  // namespace aura
