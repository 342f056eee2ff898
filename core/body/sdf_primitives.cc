#include "core/body/sdf_primitives.h"

namespace aura::sdf {

double RoundCone(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                 double ra, double rb) {
  const Eigen::Vector3d ba = b - a, pa = p - a;
  const double l2 = ba.squaredNorm();
  const double rr = ra - rb;
  const double a2 = l2 - rr * rr;
  const double il2 = 1.0 / l2;
  const double y = pa.dot(ba);
  const double z = y - l2;
  const double x2 = (pa * l2 - ba * y).squaredNorm();
  const double y2 = y * y * l2;
  const double z2 = z * z * l2;
  const double k = (rr > 0 ? 1.0 : (rr < 0 ? -1.0 : 0.0)) * rr * rr * x2;
  const double sz = z > 0 ? 1.0 : (z < 0 ? -1.0 : 0.0);
  const double sy = y > 0 ? 1.0 : (y < 0 ? -1.0 : 0.0);
  if (sz * a2 * z2 > k) return std::sqrt(x2 + z2) * il2 - rb;
  if (sy * a2 * y2 < k) return std::sqrt(x2 + y2) * il2 - ra;
  return (std::sqrt(x2 * a2 * il2) + y * rr) * il2 - ra;
}

double Ellipsoid(const Eigen::Vector3d& p, const Eigen::Vector3d& c, const Eigen::Matrix3d& axes,
                 const Eigen::Vector3d& r) {
  const Eigen::Vector3d q = axes * (p - c);
  const double k0 = q.cwiseQuotient(r).norm();
  const double k1 = q.cwiseQuotient(r.cwiseProduct(r)).norm();
  if (k1 < 1e-12) return -r.minCoeff();
  return k0 * (k0 - 1.0) / k1;
}

double RoundBox(const Eigen::Vector3d& p, const Eigen::Vector3d& c, const Eigen::Matrix3d& axes,
                const Eigen::Vector3d& h, double round) {
  const Eigen::Vector3d q =
      (axes * (p - c)).cwiseAbs() - h + Eigen::Vector3d::Constant(round);
  return q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0) - round;
}

}  // namespace aura::sdf
