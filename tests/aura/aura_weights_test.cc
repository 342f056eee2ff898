#include "core/aura/aura_weights.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "core/skeleton/joints.h"
#include "tests/aura/test_shapes.h"

namespace aura {
namespace {

// A two-bone capsule along X (upper arm x < 0, forearm x > 0) with a smooth skin transition
// of width 0.2 m around the elbow at x = 0, inside an offset capsule 0.12 m out.
class TwoBoneCapsule : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const TriMesh skin = testing::Capsule(0.06, 0.35, 20);
    const TriMesh outer = testing::Capsule(0.18, 0.35, 24);
    aura_ = new AuraMesh(testing::ShellMesh(skin, outer, Eigen::Vector3d::Zero()));
    const int ns = aura_->num_skin_vertices;
    skin_weights_ = new SkinWeights;
    skin_weights_->Resize(ns);
    for (int v = 0; v < ns; ++v) {
      const double s = std::clamp((aura_->V(v, 0) + 0.1) / 0.2, 0.0, 1.0);
      const double w = s * s * (3 - 2 * s);  // forearm weight
      const bool forearm_major = w >= 0.5;
      skin_weights_->joints.row(v) << (forearm_major ? kLeftElbow : kLeftShoulder),
          (forearm_major ? kLeftShoulder : kLeftElbow), 0, 0;
      skin_weights_->weights.row(v) << std::max(w, 1 - w), std::min(w, 1 - w), 0, 0;
      if (skin_weights_->weights(v, 1) == 0) skin_weights_->joints(v, 1) = 0;
    }
    weights_ = new SkinWeights(
        ComputeAuraWeights(aura_->V, aura_->T, ns, *skin_weights_, &report_).value());
  }
  static void TearDownTestSuite() {
    delete aura_;
    delete skin_weights_;
    delete weights_;
  }
  static double ForearmWeight(const SkinWeights& w, int v) {
    double sum = 0;
    for (int k = 0; k < SkinWeights::kMaxInfluences; ++k)
      if (w.joints(v, k) == kLeftElbow) sum += w.weights(v, k);
    return sum;
  }
  static AuraMesh* aura_;
  static SkinWeights* skin_weights_;
  static SkinWeights* weights_;
  static AuraWeightsReport report_;
};
AuraMesh* TwoBoneCapsule::aura_ = nullptr;
SkinWeights* TwoBoneCapsule::skin_weights_ = nullptr;
SkinWeights* TwoBoneCapsule::weights_ = nullptr;
AuraWeightsReport TwoBoneCapsule::report_;

TEST_F(TwoBoneCapsule, WeightsAreValidAndExactlyTheSkinsOnTheSkin) {
  ASSERT_EQ(weights_->NumVertices(), aura_->V.rows());
  EXPECT_EQ(ValidateSkinWeights(*weights_), "");
  const int ns = aura_->num_skin_vertices;
  EXPECT_TRUE(weights_->joints.topRows(ns) == skin_weights_->joints);
  EXPECT_TRUE(weights_->weights.topRows(ns) == skin_weights_->weights);
  EXPECT_EQ(report_.num_joints_solved, 2);
  EXPECT_LT(report_.max_overshoot, 0.1);
}

TEST_F(TwoBoneCapsule, FarFromTheElbowTheAuraFollowsOneBone) {
  for (int v = aura_->num_skin_vertices; v < aura_->V.rows(); ++v) {
    if (aura_->V(v, 0) < -0.3) {
      EXPECT_LT(ForearmWeight(*weights_, v), 0.02) << v;
    }
    if (aura_->V(v, 0) > 0.3) {
      EXPECT_GT(ForearmWeight(*weights_, v), 0.98) << v;
    }
  }
}

TEST_F(TwoBoneCapsule, TransitionIsMonotoneAlongTheBoneAndSmooth) {
  // Bin the off-skin vertices by x: the mean forearm weight must rise bin by bin.
  constexpr int kBins = 12;
  std::vector<double> sum(kBins, 0), count(kBins, 0);
  for (int v = aura_->num_skin_vertices; v < aura_->V.rows(); ++v) {
    const int b = static_cast<int>((aura_->V(v, 0) + 0.45) / 0.9 * kBins);
    if (b < 0 || b >= kBins) continue;
    sum[b] += ForearmWeight(*weights_, v);
    count[b] += 1;
  }
  for (int b = 1; b < kBins; ++b) {
    ASSERT_GT(count[b], 0);
    EXPECT_GE(sum[b] / count[b], sum[b - 1] / count[b - 1] - 1e-3) << "bin " << b;
  }
  // Smooth: along every tet edge the weight changes at most ~3x the skin's steepest slope
  // (1.5 / 0.2 m for the smoothstep) times the edge length.
  double max_slope = 0;
  for (int t = 0; t < aura_->T.rows(); ++t)
    for (int i = 0; i < 4; ++i)
      for (int j = i + 1; j < 4; ++j) {
        const int a = aura_->T(t, i), b = aura_->T(t, j);
        const double dw = std::abs(ForearmWeight(*weights_, a) - ForearmWeight(*weights_, b));
        max_slope = std::max(max_slope, dw / (aura_->V.row(a) - aura_->V.row(b)).norm());
      }
  EXPECT_LT(max_slope, 3 * 1.5 / 0.2);
}

}  // namespace
}  // namespace aura
