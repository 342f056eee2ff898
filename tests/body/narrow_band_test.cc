// Narrow-band sampling must extract exactly the surface of dense sampling: same vertices,
// same triangles, bit for bit (the skipped samples only need the right sign).
#include "core/body/narrow_band.h"

#include <gtest/gtest.h>

#include "core/body/implicit_body.h"
#include "core/body/proportions.h"
#include "core/geometry/iso_surface.h"

namespace aura {
namespace {

void ExpectSameSurface(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, double spacing,
                       const std::function<double(const Eigen::Vector3d&)>& f) {
  ScalarGrid dense = MakeGrid(lo, hi, spacing), band = dense;
  FillGrid(&dense, f);
  const NarrowBandStats stats = FillGridNearSurface(&band, f);
  EXPECT_LT(stats.evaluated, stats.total / 2) << "the band should skip most samples";
  const TriMesh a = ExtractIsoSurface(dense, 0.0), b = ExtractIsoSurface(band, 0.0);
  ASSERT_GT(a.F.rows(), 0);
  EXPECT_TRUE(a.V == b.V);
  EXPECT_TRUE(a.F == b.F);
}

TEST(NarrowBand, SphereMatchesDenseSampling) {
  ExpectSameSurface(Eigen::Vector3d::Constant(-0.5), Eigen::Vector3d::Constant(0.5), 0.01,
                    [](const Eigen::Vector3d& p) { return p.norm() - 0.3; });
}

TEST(NarrowBand, BodyHandMatchesDenseSampling) {
  // The hand: thin fingers, small blends and the flattest ellipsoids are where a wrong
  // Lipschitz assumption would show first.
  const BodyShape shape = BuiltInCast().front();
  const Skeleton sk = SkeletonForShape(shape);
  const ImplicitBody body(sk, shape, BodyGirth{}, shape.height_m, 0.0);
  const Eigen::Vector3d wrist = sk.rest_positions.row(kLeftWrist).transpose();
  ExpectSameSurface(wrist - Eigen::Vector3d(0.06, 0.2, 0.12), wrist + Eigen::Vector3d(0.2, 0.08, 0.12), 0.004,
                    [&](const Eigen::Vector3d& p) { return body.Value(p); });
}

}  // namespace
}  // namespace aura
