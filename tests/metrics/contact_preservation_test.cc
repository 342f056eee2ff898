#include "core/metrics/contact_preservation.h"

#include <gtest/gtest.h>

#include "tests/metrics/test_shapes.h"

namespace aura::metrics {
namespace {

using testing::Cube;
using testing::UvSphere;

ContactCounts Measure(const TriMesh& source_a, const TriMesh& source_b, const TriMesh& target_a,
                      const TriMesh& target_b, const ContactThresholds& thresholds = {}) {
  PosedSkin sa(source_a), sb(source_b), ta(target_a), tb(target_b);
  PairDistances source, target;
  return MeasureContactPreservation(&sa, &sb, &ta, &tb, thresholds, &source, &target);
}

// Unit cubes sharing the face x = 1: the 4 corners of each on that face touch the partner
// (distance 0); the other 4 are 1 m away. 8 contacts.
TEST(ContactPreservation, TouchingBoxesMovedApartOneCentimetreKeepContact) {
  const TriMesh a = Cube(1.0, Eigen::Vector3d::Zero());
  const TriMesh b = Cube(1.0, Eigen::Vector3d(1.0, 0, 0));
  const ContactCounts kept = Measure(a, b, a, Cube(1.0, Eigen::Vector3d(1.01, 0, 0)));
  EXPECT_EQ(kept.source_contacts, 8);
  EXPECT_EQ(kept.preserved, 8);
  EXPECT_DOUBLE_EQ(kept.fraction(), 1.0);
}

TEST(ContactPreservation, TouchingBoxesMovedApartFiveCentimetresLoseContact) {
  const TriMesh a = Cube(1.0, Eigen::Vector3d::Zero());
  const TriMesh b = Cube(1.0, Eigen::Vector3d(1.0, 0, 0));
  const ContactCounts lost = Measure(a, b, a, Cube(1.0, Eigen::Vector3d(1.05, 0, 0)));
  EXPECT_EQ(lost.source_contacts, 8);
  EXPECT_EQ(lost.preserved, 0);
  EXPECT_DOUBLE_EQ(lost.fraction(), 0.0);
  // The thresholds are parameters: a 6 cm target tolerance keeps the 5 cm gap.
  const ContactCounts lenient = Measure(a, b, a, Cube(1.0, Eigen::Vector3d(1.05, 0, 0)),
                                        ContactThresholds{.source_m = 0.01, .target_m = 0.06});
  EXPECT_EQ(lenient.preserved, 8);
}

// Spheres r = 0.5 touching pole to pole: the gap at polar angle t is about r t^2, so the pole
// and the first two rings (t = pi/64, pi/32: gaps 1.2 and 4.8 mm) of each are within 1 cm and
// the third (10.8 mm) is not: 2 x (1 + 2 x 64) = 258 contacts. 1 cm apart, all gaps are
// <= 1.5 cm < 2 cm; 5 cm apart, none is.
TEST(ContactPreservation, TouchingSpheres) {
  const TriMesh a = UvSphere(Eigen::Vector3d::Zero(), 0.5, 64, 64);
  const TriMesh b = UvSphere(Eigen::Vector3d(0, 0, 1.0), 0.5, 64, 64);
  const ContactCounts kept = Measure(a, b, a, UvSphere(Eigen::Vector3d(0, 0, 1.01), 0.5, 64, 64));
  EXPECT_EQ(kept.source_contacts, 258);
  EXPECT_DOUBLE_EQ(kept.fraction(), 1.0);
  const ContactCounts lost = Measure(a, b, a, UvSphere(Eigen::Vector3d(0, 0, 1.05), 0.5, 64, 64));
  EXPECT_EQ(lost.source_contacts, 258);
  EXPECT_DOUBLE_EQ(lost.fraction(), 0.0);
}

// Penetrating source vertices are contacts too (signed distance <= 1 cm), and a target that
// is just as deep keeps them.
TEST(ContactPreservation, InsideCountsAsContact) {
  const TriMesh a = Cube(1.0, Eigen::Vector3d::Zero());
  const TriMesh b = Cube(0.5, Eigen::Vector3d(0.9, 0.25, 0.25));  // 4 corners 10 cm inside A
  const ContactCounts c = Measure(a, b, a, b);
  EXPECT_EQ(c.source_contacts, 4);
  EXPECT_EQ(c.preserved, 4);
}

TEST(ContactPreservation, NoContactsIsFractionOneButZeroCount) {
  const TriMesh a = Cube(1.0, Eigen::Vector3d::Zero());
  const TriMesh b = Cube(1.0, Eigen::Vector3d(2.0, 0, 0));
  const ContactCounts c = Measure(a, b, a, b);
  EXPECT_EQ(c.source_contacts, 0);
  EXPECT_DOUBLE_EQ(c.fraction(), 1.0);
}

}  // namespace
}  // namespace aura::metrics
