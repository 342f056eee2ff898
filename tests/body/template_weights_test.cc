#include "core/body/template_weights.h"

#include <gtest/gtest.h>

#include <array>

#include "core/body/proportions.h"
#include "tests/body/shared_model.h"

namespace aura {
namespace {

using testing_body::SharedModel;

std::array<double, kNumJoints> Dense(const SkinWeights& w, int v) {
  std::array<double, kNumJoints> d{};
  for (int k = 0; k < SkinWeights::kMaxInfluences; ++k) d[w.joints(v, k)] += w.weights(v, k);
  return d;
}

TEST(TemplateWeights, ValidAndSmoothAcrossEdges) {
  const Body& t = SharedModel().Template();
  EXPECT_EQ(ValidateSkinWeights(t.weights), "");
  // Smoothness: LBS tears or creases where a joint's weight jumps between neighbours. The
  // transition over a joint spans several edges, so no edge may change a weight by more than
  // 0.5, and 99% of edges by less than 0.25.
  double worst = 0;
  int big = 0, edges = 0;
  for (int f = 0; f < t.skin.F.rows(); ++f) {
    for (int i = 0; i < 3; ++i) {
      const auto a = Dense(t.weights, t.skin.F(f, i)), b = Dense(t.weights, t.skin.F(f, (i + 1) % 3));
      double diff = 0;
      for (int j = 0; j < kNumJoints; ++j) diff = std::max(diff, std::abs(a[j] - b[j]));
      worst = std::max(worst, diff);
      big += diff > 0.25;
      ++edges;
    }
  }
  std::printf("max weight change across an edge %.3f, %.2f%% of edges above 0.25\n", worst, 100.0 * big / edges);
  EXPECT_LT(worst, 0.5);
  EXPECT_LT(big, 0.01 * edges);
}

TEST(TemplateWeights, EveryJointDrivesSomeSkinAndFingertipsFollowTheirFingers) {
  const Body& t = SharedModel().Template();
  std::array<int, kNumJoints> dominant_count{};
  for (int v = 0; v < t.skin.V.rows(); ++v) ++dominant_count[t.weights.DominantJoint(v)];
  for (int j = 0; j < kNumJoints; ++j) EXPECT_GT(dominant_count[j], 5) << kJointNames[j];
  for (int j3 : {kLeftIndex3, kLeftMiddle3, kLeftPinky3, kLeftRing3, kLeftThumb3, kRightIndex3,
                 kRightThumb3}) {
    const Eigen::Vector3d tip = FingertipCentre(t.skeleton, j3);
    int nearest = 0;
    (t.skin.V.rowwise() - tip.transpose()).rowwise().squaredNorm().minCoeff(&nearest);
    EXPECT_EQ(t.weights.DominantJoint(nearest), j3) << kJointNames[j3];
    EXPECT_GT(t.weights.weights(nearest, 0), 0.6) << kJointNames[j3];
  }
}

// Number of times the open segment a-b crosses the skin (Moller-Trumbore per triangle).
int Crossings(const TriMesh& m, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  int n = 0;
  const Eigen::Vector3d d = b - a;
  for (int f = 0; f < m.F.rows(); ++f) {
    const Eigen::Vector3d p0 = m.V.row(m.F(f, 0)), p1 = m.V.row(m.F(f, 1)), p2 = m.V.row(m.F(f, 2));
    const Eigen::Vector3d e1 = p1 - p0, e2 = p2 - p0, h = d.cross(e2);
    const double det = e1.dot(h);
    if (std::abs(det) < 1e-15) continue;
    const Eigen::Vector3d s = a - p0;
    const double u = s.dot(h) / det;
    const Eigen::Vector3d q = s.cross(e1);
    const double v = d.dot(q) / det, t = e2.dot(q) / det;
    n += u >= 0 && v >= 0 && u + v <= 1 && t > 0 && t < 1;
  }
  return n;
}

TEST(TemplateSkin, FingersAndThumbAreSeparate) {
  // From inside one finger to inside its neighbour, at the middle joint and at the tip, the
  // segment must leave the skin and enter it again (2 crossings); a web or a fused finger
  // would give 0. Thumb: from its last joint to the index finger's middle joint.
  const Body& t = SharedModel().Template();
  auto P = [&](int j) -> Eigen::Vector3d { return t.skeleton.rest_positions.row(j).transpose(); };
  for (int off : {0, kRightIndex1 - kLeftIndex1}) {
    const int chain[4] = {kLeftIndex1, kLeftMiddle1, kLeftRing1, kLeftPinky1};  // adjacency order
    for (int i = 0; i + 1 < 4; ++i) {
      const int a = chain[i] + off, b = chain[i + 1] + off;
      EXPECT_EQ(Crossings(t.skin, P(a + 1), P(b + 1)), 2) << kJointNames[a] << " / " << kJointNames[b];
      EXPECT_EQ(Crossings(t.skin, FingertipCentre(t.skeleton, a + 2), FingertipCentre(t.skeleton, b + 2)), 2)
          << kJointNames[a] << " / " << kJointNames[b] << " tips";
    }
    EXPECT_EQ(Crossings(t.skin, P(kLeftThumb3 + off), P(kLeftIndex2 + off)), 2) << "thumb";
    EXPECT_EQ(Crossings(t.skin, FingertipCentre(t.skeleton, kLeftThumb3 + off),
                        FingertipCentre(t.skeleton, kLeftIndex3 + off)), 2)
        << "thumb tip";
  }
}

}  // namespace
}  // namespace aura
