// Closed meshes with known geometry for the metrics tests: the geometry tests' sphere and cube,
// plus a translation helper.
#pragma once

#include <Eigen/Core>

#include "core/common/types.h"
#include "tests/geometry/test_meshes.h"

namespace aura::metrics::testing {

using testing_meshes::Cube;
using testing_meshes::UvSphere;

inline Vertices Translated(const Vertices& V, const Eigen::Vector3d& offset) {
  Vertices out = V;
  out.rowwise() += offset.transpose();
  return out;
}

}  // namespace aura::metrics::testing
