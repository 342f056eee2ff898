#include "core/geometry/triangle_intersection.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace aura {
namespace {

// Below this |cross| / (edge length product) a triangle is treated as degenerate and two
// planes as parallel: the normal direction is then mostly rounding noise.
constexpr double kDegenerateSine = 1e-12;

// Unit normal of (a, b, c), or false if the triangle is degenerate.
bool UnitNormal(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                Eigen::Vector3d* n) {
  const Eigen::Vector3d u = b - a, v = c - a;
  const Eigen::Vector3d cr = u.cross(v);
  const double len = cr.norm();
  if (!(len > kDegenerateSine * u.norm() * v.norm())) return false;
  *n = cr / len;
  return true;
}

double SnapToZero(double d, double eps) { return std::abs(d) <= eps ? 0.0 : d; }

bool AllSameStrictSign(const double d[3]) {
  return (d[0] > 0 && d[1] > 0 && d[2] > 0) || (d[0] < 0 && d[1] < 0 && d[2] < 0);
}

// --- 2D helpers for coplanar configurations (points projected by dropping one axis). ------

double Cross2(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

double PointSegmentDistance2(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                             const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}

bool SegmentsWithin2(const Eigen::Vector2d& p0, const Eigen::Vector2d& p1,
                     const Eigen::Vector2d& q0, const Eigen::Vector2d& q1, double eps) {
  const double d0 = Cross2(p1 - p0, q0 - p0), d1 = Cross2(p1 - p0, q1 - p0);
  const double d2 = Cross2(q1 - q0, p0 - q0), d3 = Cross2(q1 - q0, p1 - q0);
  if (((d0 > 0 && d1 < 0) || (d0 < 0 && d1 > 0)) && ((d2 > 0 && d3 < 0) || (d2 < 0 && d3 > 0))) {
    return true;  // proper crossing
  }
  return std::min({PointSegmentDistance2(q0, p0, p1), PointSegmentDistance2(q1, p0, p1),
                   PointSegmentDistance2(p0, q0, q1), PointSegmentDistance2(p1, q0, q1)}) <= eps;
}

// Inside or within eps of triangle t (either orientation).
bool PointInTriangle2(const Eigen::Vector2d& p, const Eigen::Vector2d t[3], double eps) {
  const double area2 = Cross2(t[1] - t[0], t[2] - t[0]);
  const double sign = area2 >= 0 ? 1.0 : -1.0;
  for (int e = 0; e < 3; ++e) {
    const Eigen::Vector2d& u = t[e];
    const Eigen::Vector2d& v = t[(e + 1) % 3];
    const double len = (v - u).norm();
    if (sign * Cross2(v - u, p - u) < -eps * len) return false;
  }
  return true;
}

// Drops the coordinate where the normal is largest, which keeps projected areas within a
// factor sqrt(3) of the true ones.
Eigen::Vector2d Project(const Eigen::Vector3d& p, int drop) {
  return drop == 0 ? Eigen::Vector2d(p.y(), p.z())
                   : drop == 1 ? Eigen::Vector2d(p.z(), p.x()) : Eigen::Vector2d(p.x(), p.y());
}

bool CoplanarTrianglesIntersect(const Eigen::Vector3d a[3], const Eigen::Vector3d b[3],
                                const Eigen::Vector3d& n, double eps) {
  int drop = 0;
  n.cwiseAbs().maxCoeff(&drop);
  Eigen::Vector2d pa[3], pb[3];
  for (int i = 0; i < 3; ++i) {
    pa[i] = Project(a[i], drop);
    pb[i] = Project(b[i], drop);
  }
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      if (SegmentsWithin2(pa[i], pa[(i + 1) % 3], pb[j], pb[(j + 1) % 3], eps)) return true;
    }
  }
  return PointInTriangle2(pa[0], pb, eps) || PointInTriangle2(pb[0], pa, eps);
}

// The interval that triangle t (with snapped signed distances d to the other plane) covers on
// the planes' intersection line, as projections onto the unit direction dir.
void IntervalOnLine(const Eigen::Vector3d t[3], const double d[3], const Eigen::Vector3d& dir,
                    double* lo, double* hi) {
  *lo = INFINITY;
  *hi = -INFINITY;
  auto add = [&](const Eigen::Vector3d& p) {
    const double s = dir.dot(p);
    *lo = std::min(*lo, s);
    *hi = std::max(*hi, s);
  };
  for (int i = 0; i < 3; ++i) {
    const int j = (i + 1) % 3;
    if (d[i] == 0) add(t[i]);
    if ((d[i] > 0 && d[j] < 0) || (d[i] < 0 && d[j] > 0)) {
      add(t[i] + (d[i] / (d[i] - d[j])) * (t[j] - t[i]));
    }
  }
}

}  // namespace

bool TrianglesIntersect(const Eigen::Vector3d& a0, const Eigen::Vector3d& a1,
                        const Eigen::Vector3d& a2, const Eigen::Vector3d& b0,
                        const Eigen::Vector3d& b1, const Eigen::Vector3d& b2, double eps) {
  const Eigen::Vector3d a[3] = {a0, a1, a2}, b[3] = {b0, b1, b2};
  Eigen::Vector3d na, nb;
  if (!UnitNormal(a0, a1, a2, &na) || !UnitNormal(b0, b1, b2, &nb)) return false;
  double da[3], db[3];
  for (int i = 0; i < 3; ++i) da[i] = SnapToZero(nb.dot(a[i] - b0), eps);
  if (AllSameStrictSign(da)) return false;
  for (int i = 0; i < 3; ++i) db[i] = SnapToZero(na.dot(b[i] - a0), eps);
  if (AllSameStrictSign(db)) return false;

  const Eigen::Vector3d line = na.cross(nb);
  const bool coplanar = (da[0] == 0 && da[1] == 0 && da[2] == 0) ||
                        (db[0] == 0 && db[1] == 0 && db[2] == 0) ||
                        line.norm() <= kDegenerateSine;
  if (coplanar) return CoplanarTrianglesIntersect(a, b, na, eps);

  const Eigen::Vector3d dir = line.normalized();
  double lo_a, hi_a, lo_b, hi_b;
  IntervalOnLine(a, da, dir, &lo_a, &hi_a);
  IntervalOnLine(b, db, dir, &lo_b, &hi_b);
  return hi_a >= lo_b - eps && hi_b >= lo_a - eps;
}

bool SegmentIntersectsTriangle(const Eigen::Vector3d& p, const Eigen::Vector3d& q,
                               const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                               const Eigen::Vector3d& c, double eps) {
  Eigen::Vector3d n;
  if (!UnitNormal(a, b, c, &n)) return false;
  const double dp = SnapToZero(n.dot(p - a), eps), dq = SnapToZero(n.dot(q - a), eps);
  if ((dp > 0 && dq > 0) || (dp < 0 && dq < 0)) return false;
  const Eigen::Vector3d t[3] = {a, b, c};
  if (dp == 0 && dq == 0) {
    int drop = 0;
    n.cwiseAbs().maxCoeff(&drop);
    const Eigen::Vector2d pp = Project(p, drop), pq = Project(q, drop);
    const Eigen::Vector2d pt[3] = {Project(a, drop), Project(b, drop), Project(c, drop)};
    if (PointInTriangle2(pp, pt, eps) || PointInTriangle2(pq, pt, eps)) return true;
    for (int e = 0; e < 3; ++e) {
      if (SegmentsWithin2(pp, pq, pt[e], pt[(e + 1) % 3], eps)) return true;
    }
    return false;
  }
  const Eigen::Vector3d x = dp == 0 ? p : dq == 0 ? q : Eigen::Vector3d(p + (dp / (dp - dq)) * (q - p));
  for (int e = 0; e < 3; ++e) {
    const Eigen::Vector3d& u = t[e];
    const Eigen::Vector3d& v = t[(e + 1) % 3];
    // Signed distance of x from edge u-v within the plane, positive on the triangle's side.
    if (n.dot((v - u).cross(x - u)) < -eps * (v - u).norm()) return false;
  }
  return true;
}

}  // namespace aura
