// Closed meshes with known geometry for the metrics tests (kept here, not shared with other
// areas' test helpers, so their edits cannot break these known answers).
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <numbers>

#include "core/common/types.h"

namespace aura::metrics::testing {

// Latitude-longitude sphere, outward faces: poles at center +- radius z (vertex 0 is +z,
// vertex 1 is -z), then `stacks - 1` rings of `slices` vertices, all exactly on the sphere.
inline TriMesh UvSphere(const Eigen::Vector3d& center, double radius, int slices, int stacks) {
  TriMesh m;
  const int rings = stacks - 1;
  m.V.resize(2 + slices * rings, 3);
  m.V.row(0) = (center + Eigen::Vector3d(0, 0, radius)).transpose();
  m.V.row(1) = (center - Eigen::Vector3d(0, 0, radius)).transpose();
  auto ring_vertex = [&](int ring, int s) { return 2 + ring * slices + (s % slices); };
  for (int ring = 0; ring < rings; ++ring) {
    const double theta = std::numbers::pi * (ring + 1) / stacks;
    for (int s = 0; s < slices; ++s) {
      const double phi = 2.0 * std::numbers::pi * s / slices;
      m.V.row(ring_vertex(ring, s)) =
          (center + radius * Eigen::Vector3d(std::sin(theta) * std::cos(phi),
                                             std::sin(theta) * std::sin(phi), std::cos(theta)))
              .transpose();
    }
  }
  m.F.resize(2 * slices * rings, 3);
  int f = 0;
  for (int s = 0; s < slices; ++s) {
    m.F.row(f++) << 0, ring_vertex(0, s), ring_vertex(0, s + 1);
    m.F.row(f++) << 1, ring_vertex(rings - 1, s + 1), ring_vertex(rings - 1, s);
  }
  for (int ring = 0; ring + 1 < rings; ++ring) {
    for (int s = 0; s < slices; ++s) {
      const int a = ring_vertex(ring, s), b = ring_vertex(ring, s + 1);
      const int c = ring_vertex(ring + 1, s), d = ring_vertex(ring + 1, s + 1);
      m.F.row(f++) << a, c, d;
      m.F.row(f++) << a, d, b;
    }
  }
  return m;
}

// The cube [lo, lo + size]^3, 8 vertices, 12 outward triangles.
inline TriMesh Cube(double size, const Eigen::Vector3d& lo) {
  TriMesh m;
  m.V.resize(8, 3);
  for (int i = 0; i < 8; ++i) {
    m.V.row(i) = (lo + size * Eigen::Vector3d(i & 1, (i >> 1) & 1, (i >> 2) & 1)).transpose();
  }
  m.F.resize(12, 3);
  m.F << 0, 2, 3, 0, 3, 1,  // z = lo
      4, 5, 7, 4, 7, 6,     // z = hi
      0, 1, 5, 0, 5, 4,     // y = lo
      2, 6, 7, 2, 7, 3,     // y = hi
      0, 4, 6, 0, 6, 2,     // x = lo
      1, 3, 7, 1, 7, 5;     // x = hi
  return m;
}

// The mesh's vertices moved by `offset` (a rigid translation, as a "posed" frame).
inline Vertices Translated(const Vertices& V, const Eigen::Vector3d& offset) {
  Vertices out = V;
  out.rowwise() += offset.transpose();
  return out;
}

}  // namespace aura::metrics::testing
