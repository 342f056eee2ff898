// Small meshes with known geometry shared by the geometry tests.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <numbers>

#include "core/common/types.h"

namespace aura::testing_meshes {

// The cube [0,1]^3 (or [lo, lo + size]^3): vertex i = (i & 1, (i >> 1) & 1, (i >> 2) & 1),
// 12 triangles counter-clockwise from outside.
inline TriMesh Cube(double size = 1.0, const Eigen::Vector3d& lo = Eigen::Vector3d::Zero()) {
  TriMesh m;
  m.V.resize(8, 3);
  for (int i = 0; i < 8; ++i) {
    m.V.row(i) = (lo + size * Eigen::Vector3d(i & 1, (i >> 1) & 1, (i >> 2) & 1)).transpose();
  }
  m.F.resize(12, 3);
  m.F << 0, 2, 3, 0, 3, 1,  // z = 0
      4, 5, 7, 4, 7, 6,     // z = 1
      0, 1, 5, 0, 5, 4,     // y = 0
      2, 6, 7, 2, 7, 3,     // y = 1
      0, 4, 6, 0, 6, 2,     // x = 0
      1, 3, 7, 1, 7, 5;     // x = 1
  return m;
}

// The corner tetrahedron (0, e_x, e_y, e_z) as a closed surface, outward faces.
inline TriMesh CornerTetrahedron() {
  TriMesh m;
  m.V.resize(4, 3);
  m.V << 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1;
  m.F.resize(4, 3);
  m.F << 0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3;
  return m;
}

// Latitude-longitude sphere: 2 poles plus slices * (stacks - 1) ring vertices,
// 2 * slices * (stacks - 1) faces, counter-clockwise from outside. Vertices lie exactly on
// the sphere; the polyhedron is inscribed, so it lies inside it.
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

// Two meshes as one (indices of b shifted).
inline TriMesh Merge(const TriMesh& a, const TriMesh& b) {
  TriMesh m;
  m.V.resize(a.V.rows() + b.V.rows(), 3);
  m.V << a.V, b.V;
  m.F.resize(a.F.rows() + b.F.rows(), 3);
  m.F << a.F, (b.F.array() + static_cast<int>(a.V.rows())).matrix();
  return m;
}

}  // namespace aura::testing_meshes
