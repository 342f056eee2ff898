#include "core/geometry/tetrahedron.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace aura {

double SignedVolume(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                    const Eigen::Vector3d& c, const Eigen::Vector3d& d) {
  return (b - a).dot((c - a).cross(d - a)) / 6.0;
}

Eigen::Vector4d Barycentric(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                            const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                            const Eigen::Vector3d& d) {
  const double volume = SignedVolume(a, b, c, d);
  return Eigen::Vector4d(SignedVolume(p, b, c, d), SignedVolume(a, p, c, d),
                         SignedVolume(a, b, p, d), SignedVolume(a, b, c, p)) /
         volume;
}

bool ContainsPoint(const Eigen::Vector4d& barycentric, double eps) {
  return (barycentric.array() >= -eps).all();
}

std::vector<std::vector<int>> TetsAroundVertices(const Tetrahedra& T, int num_vertices) {
  std::vector<std::vector<int>> out(num_vertices);
  for (int t = 0; t < T.rows(); ++t) {
    for (int k = 0; k < 4; ++k) out[T(t, k)].push_back(t);
  }
  return out;
}

double MinSignedVolume(const Vertices& V, const Tetrahedra& T) {
  double min_volume = std::numeric_limits<double>::infinity();
  for (Eigen::Index t = 0; t < T.rows(); ++t) {
    min_volume = std::min(min_volume, SignedVolume(V.row(T(t, 0)).transpose(),
                                                   V.row(T(t, 1)).transpose(),
                                                   V.row(T(t, 2)).transpose(),
                                                   V.row(T(t, 3)).transpose()));
  }
  return min_volume;
}

double RadiusEdgeRatio(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                       const Eigen::Vector3d& c, const Eigen::Vector3d& d) {
  const Eigen::Vector3d u = b - a, v = c - a, w = d - a;
  const double six_volume = u.dot(v.cross(w));
  if (six_volume == 0.0) return std::numeric_limits<double>::infinity();
  // Circumcentre relative to a: the point equidistant from all four vertices.
  const Eigen::Vector3d center = (u.squaredNorm() * v.cross(w) + v.squaredNorm() * w.cross(u) +
                                  w.squaredNorm() * u.cross(v)) /
                                 (2.0 * six_volume);
  const double shortest = std::sqrt(std::min({u.squaredNorm(), v.squaredNorm(), w.squaredNorm(),
                                              (c - b).squaredNorm(), (d - b).squaredNorm(),
                                              (d - c).squaredNorm()}));
  return center.norm() / shortest;
}

double MinDihedralAngleDeg(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                           const Eigen::Vector3d& c, const Eigen::Vector3d& d) {
  const Eigen::Vector3d p[4] = {a, b, c, d};
  // Outward unit normal of the face opposite each vertex.
  Eigen::Vector3d n[4];
  for (int i = 0; i < 4; ++i) {
    const Eigen::Vector3d& x = p[(i + 1) % 4];
    const Eigen::Vector3d& y = p[(i + 2) % 4];
    const Eigen::Vector3d& z = p[(i + 3) % 4];
    Eigen::Vector3d m = (y - x).cross(z - x);
    if (m.dot(p[i] - x) > 0) m = -m;
    const double len = m.norm();
    if (len == 0.0) return 0.0;
    n[i] = m / len;
  }
  // The edge opposite the pair of faces (i, j) has interior dihedral angle
  // pi - angle(n_i, n_j).
  double min_angle = std::numbers::pi;
  for (int i = 0; i < 4; ++i) {
    for (int j = i + 1; j < 4; ++j) {
      const double cosine = std::clamp(n[i].dot(n[j]), -1.0, 1.0);
      min_angle = std::min(min_angle, std::numbers::pi - std::acos(cosine));
    }
  }
  if (SignedVolume(a, b, c, d) == 0.0) return 0.0;
  return min_angle * 180.0 / std::numbers::pi;
}

}  // namespace aura
