// A character's body at rest: skeleton, closed skin and its skinning weights. Built-in bodies
// come from the parametric body model (body_model.h); imported ones from glTF files. Every
// body of one family shares the skin topology of its template, vertex by vertex.
#pragma once

#include <string>

#include "core/common/types.h"
#include "core/skeleton/skeleton.h"
#include "core/skinning/skin_weights.h"

namespace aura {

struct Body {
  std::string name;
  Skeleton skeleton;    // rest joint positions, metres, character frame
  TriMesh skin;         // rest pose, character frame: closed, 2-manifold, outward-oriented
  SkinWeights weights;  // one row per skin vertex
  double height_m = 0;  // sole to crown at rest
  double mass_kg = 0;   // enclosed volume times body density (or as given by the source)
};

}  // namespace aura
