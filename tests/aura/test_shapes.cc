#include "tests/aura/test_shapes.h"

#include <cmath>
#include <map>
#include <utility>

#include "core/aura/tetgen_runner.h"

namespace aura::testing {
namespace {

void OrientOutward(TriMesh* m) {
  double vol = 0;
  for (int f = 0; f < m->F.rows(); ++f)
    vol += m->V.row(m->F(f, 0)).dot(m->V.row(m->F(f, 1)).cross(m->V.row(m->F(f, 2))));
  if (vol < 0) m->F.col(1).swap(m->F.col(2));
}

}  // namespace

TriMesh Icosphere(double radius, int subdivisions, const Eigen::Vector3d& center) {
  const double p = (1 + std::sqrt(5.0)) / 2;
  std::vector<Eigen::Vector3d> v = {{-1, p, 0}, {1, p, 0}, {-1, -p, 0}, {1, -p, 0},
                                    {0, -1, p}, {0, 1, p}, {0, -1, -p}, {0, 1, -p},
                                    {p, 0, -1}, {p, 0, 1}, {-p, 0, -1}, {-p, 0, 1}};
  std::vector<std::array<int, 3>> f = {
      {0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
      {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
      {3, 8, 9},  {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
  for (auto& x : v) x.normalize();
  for (int s = 0; s < subdivisions; ++s) {
    std::map<std::pair<int, int>, int> mid;
    auto midpoint = [&](int a, int b) {
      const auto key = std::minmax(a, b);
      auto [it, inserted] = mid.try_emplace(key, static_cast<int>(v.size()));
      if (inserted) v.push_back((v[a] + v[b]).normalized());
      return it->second;
    };
    std::vector<std::array<int, 3>> g;
    for (const auto& t : f) {
      const int ab = midpoint(t[0], t[1]), bc = midpoint(t[1], t[2]), ca = midpoint(t[2], t[0]);
      g.push_back({t[0], ab, ca});
      g.push_back({t[1], bc, ab});
      g.push_back({t[2], ca, bc});
      g.push_back({ab, bc, ca});
    }
    f = std::move(g);
  }
  TriMesh m;
  m.V.resize(v.size(), 3);
  for (size_t i = 0; i < v.size(); ++i) m.V.row(i) = (center + radius * v[i]).transpose();
  m.F.resize(f.size(), 3);
  for (size_t i = 0; i < f.size(); ++i) m.F.row(i) << f[i][0], f[i][1], f[i][2];
  OrientOutward(&m);
  return m;
}

TriMesh Capsule(double r, double h, int n) {
  // Rings from the -X pole to the +X pole, spaced about one edge length 2 pi r / n apart.
  std::vector<std::pair<double, double>> rings;  // (x, ring radius)
  const int cap = std::max(2, n / 4);
  for (int i = 1; i <= cap; ++i) {
    const double a = M_PI / 2 * i / cap;
    rings.push_back({-h - r * std::cos(a), r * std::sin(a)});
  }
  const int cyl = std::max(1, static_cast<int>(std::round(2 * h / (2 * M_PI * r / n))));
  for (int j = 1; j < cyl; ++j) rings.push_back({-h + 2 * h * j / cyl, r});
  for (int i = cap; i >= 1; --i) {
    const double a = M_PI / 2 * i / cap;
    rings.push_back({h + r * std::cos(a), r * std::sin(a)});
  }
  const int nr = static_cast<int>(rings.size());
  TriMesh m;
  m.V.resize(nr * n + 2, 3);
  for (int k = 0; k < nr; ++k)
    for (int s = 0; s < n; ++s) {
      // Alternate rings are rotated half a segment so the triangles are near equilateral.
      const double phi = 2 * M_PI * (s + 0.5 * (k % 2)) / n;
      m.V.row(k * n + s) << rings[k].first, rings[k].second * std::cos(phi),
          rings[k].second * std::sin(phi);
    }
  const int south = nr * n, north = nr * n + 1;
  m.V.row(south) << -h - r, 0, 0;
  m.V.row(north) << h + r, 0, 0;
  std::vector<std::array<int, 3>> f;
  for (int s = 0; s < n; ++s) {
    f.push_back({south, (s + 1) % n, s});
    f.push_back({north, (nr - 1) * n + s, (nr - 1) * n + (s + 1) % n});
  }
  for (int k = 0; k + 1 < nr; ++k)
    for (int s = 0; s < n; ++s) {
      const int a = k * n + s, b = k * n + (s + 1) % n, c = (k + 1) * n + s,
                d = (k + 1) * n + (s + 1) % n;
      if (k % 2 == 0) {
        f.push_back({a, b, c});
        f.push_back({b, d, c});
      } else {
        f.push_back({a, d, c});
        f.push_back({a, b, d});
      }
    }
  m.F.resize(f.size(), 3);
  for (size_t i = 0; i < f.size(); ++i) m.F.row(i) << f[i][0], f[i][1], f[i][2];
  OrientOutward(&m);
  return m;
}

AuraMesh ShellMesh(const TriMesh& inner, const TriMesh& outer, const Eigen::Vector3d& inside,
                   double radius_edge) {
  const int ns = static_cast<int>(inner.V.rows());
  TetgenInput in;
  in.points.resize(ns + outer.V.rows(), 3);
  in.points << inner.V, outer.V;
  in.facets.resize(inner.F.rows() + outer.F.rows(), 3);
  in.facets << inner.F, (outer.F.array() + ns).matrix();
  in.facet_markers.assign(inner.F.rows(), 1);
  in.facet_markers.resize(in.facets.rows(), 2);
  in.holes = inside.transpose();
  const TetgenOutput out = RunTetgen(in, TetgenSwitches(radius_edge, 12)).value();
  AuraMesh aura;
  aura.V = out.V;
  aura.T = out.T;
  aura.num_skin_vertices = ns;
  aura.outer_faces = (outer.F.array() + ns).matrix();
  for (int t = 0; t < aura.T.rows(); ++t) {
    const Eigen::RowVector3d a = aura.V.row(aura.T(t, 0));
    if ((aura.V.row(aura.T(t, 1)) - a)
            .dot((aura.V.row(aura.T(t, 2)) - a).cross(aura.V.row(aura.T(t, 3)) - a)) < 0)
      std::swap(aura.T(t, 2), aura.T(t, 3));
  }
  return aura;
}

Skeleton TPoseSkeleton() {
  Skeleton s;
  auto set = [&](int j, double x, double y, double z) { s.rest_positions.row(j) << x, y, z; };
  set(kPelvis, 0, 0.95, 0);
  set(kSpine1, 0, 1.05, -0.01);
  set(kSpine2, 0, 1.18, 0);
  set(kSpine3, 0, 1.30, 0.01);
  set(kNeck, 0, 1.50, -0.01);
  set(kHead, 0, 1.60, 0.02);
  for (int side = 0; side < 2; ++side) {
    const double sx = side == 0 ? 1 : -1;  // left at +X
    auto J = [&](int left, int right) { return side == 0 ? left : right; };
    set(J(kLeftHip, kRightHip), sx * 0.09, 0.88, 0);
    set(J(kLeftKnee, kRightKnee), sx * 0.10, 0.48, 0.01);
    set(J(kLeftAnkle, kRightAnkle), sx * 0.10, 0.08, -0.03);
    set(J(kLeftFoot, kRightFoot), sx * 0.11, 0.02, 0.11);
    set(J(kLeftCollar, kRightCollar), sx * 0.07, 1.42, 0);
    set(J(kLeftShoulder, kRightShoulder), sx * 0.18, 1.43, -0.01);
    set(J(kLeftElbow, kRightElbow), sx * 0.45, 1.43, -0.02);
    set(J(kLeftWrist, kRightWrist), sx * 0.70, 1.43, -0.01);
    const int first = J(kLeftIndex1, kRightIndex1);
    for (int finger = 0; finger < 5; ++finger)
      for (int seg = 0; seg < 3; ++seg) {
        const double z = finger == 4 ? 0.04 : 0.03 - 0.02 * finger;
        const double x0 = finger == 4 ? 0.73 : 0.79;
        set(first + 3 * finger + seg, sx * (x0 + 0.03 * seg), 1.42, z);
      }
  }
  return s;
}

}  // namespace aura::testing
