#include "core/aura/body_parts.h"

#include <algorithm>
#include <limits>

#include "core/skeleton/joints.h"
#include "core/skinning/linear_blend.h"

namespace aura {

BodyPart PartOfJoint(int joint) {
  switch (joint) {
    case kPelvis: return kPartPelvis;
    case kSpine1: case kSpine2: return kPartSpine;
    case kSpine3: case kLeftCollar: case kRightCollar: return kPartChest;
    case kNeck: case kHead: return kPartHead;
    case kLeftShoulder: return kPartLeftUpperArm;
    case kRightShoulder: return kPartRightUpperArm;
    case kLeftElbow: return kPartLeftForearm;
    case kRightElbow: return kPartRightForearm;
    case kLeftHip: return kPartLeftThigh;
    case kRightHip: return kPartRightThigh;
    case kLeftKnee: return kPartLeftShin;
    case kRightKnee: return kPartRightShin;
    case kLeftAnkle: case kLeftFoot: return kPartLeftFoot;
    case kRightAnkle: case kRightFoot: return kPartRightFoot;
    default: break;
  }
  // Wrists and fingers: left wrist and left fingers are left hand.
  if (joint == kLeftWrist || (joint >= kLeftIndex1 && joint <= kLeftThumb3)) return kPartLeftHand;
  return kPartRightHand;
}

PartBone BoneOfPart(int part) {
  static constexpr std::array<PartBone, kNumBodyParts> kBones = {{
      {kPelvis, kSpine1},          {kSpine1, kSpine2},
      {kSpine3, kNeck},            {kNeck, kHead},
      {kLeftShoulder, kLeftElbow}, {kRightShoulder, kRightElbow},
      {kLeftElbow, kLeftWrist},    {kRightElbow, kRightWrist},
      {kLeftWrist, kLeftMiddle1},  {kRightWrist, kRightMiddle1},
      {kLeftHip, kLeftKnee},       {kRightHip, kRightKnee},
      {kLeftKnee, kLeftAnkle},     {kRightKnee, kRightAnkle},
      {kLeftAnkle, kLeftFoot},     {kRightAnkle, kRightFoot},
  }};
  return kBones[part];
}

std::vector<uint8_t> VertexParts(const SkinWeights& weights) {
  std::vector<uint8_t> parts(weights.NumVertices());
  for (int v = 0; v < weights.NumVertices(); ++v) {
    // Dominant joint: weights are sorted, but pick the max explicitly in case of ties.
    int best = 0;
    for (int k = 1; k < SkinWeights::kMaxInfluences; ++k)
      if (weights.weights(v, k) > weights.weights(v, best)) best = k;
    parts[v] = PartOfJoint(weights.joints(v, best));
  }
  return parts;
}

std::vector<uint8_t> TetParts(const Tetrahedra& T, const std::vector<uint8_t>& vertex_part) {
  std::vector<uint8_t> parts(T.rows());
  for (int t = 0; t < T.rows(); ++t) {
    int best_count = 0;
    uint8_t best = vertex_part[T(t, 0)];
    for (int i = 0; i < 4; ++i) {  // first vertex in T order wins a tie
      const uint8_t p = vertex_part[T(t, i)];
      int count = 0;
      for (int k = 0; k < 4; ++k) count += vertex_part[T(t, k)] == p;
      if (count > best_count) best_count = count, best = p;
    }
    parts[t] = best;
  }
  return parts;
}

bool BoneCylinder::Contains(const Eigen::Vector3d& p, const JointTransforms& joints) const {
  const Eigen::Vector3d q =
      joints.world_rotation[joint].transpose() * (p - joints.world_position[joint]) -
      axis_origin_bone;
  const double t = q.dot(axis_dir_bone);
  if (t < min_t_m || t > max_t_m) return false;
  return (q - t * axis_dir_bone).squaredNorm() <= radius_m * radius_m;
}

PartCylinders ComputePartCylinders(const Skeleton& skeleton, const AuraMesh& aura,
                                   const std::vector<Pose>& poses, double margin_m,
                                   double relative_margin) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  // Running extents per part: radius, min t, max t; [0] inner (skin), [1] outer (all).
  struct Extent { double r = 0, lo = kInf, hi = -kInf; };
  std::array<std::array<Extent, 2>, kNumBodyParts> ext{};
  std::array<Eigen::Vector3d, kNumBodyParts> dir;
  for (int p = 0; p < kNumBodyParts; ++p) {
    const PartBone b = BoneOfPart(p);
    dir[p] = (skeleton.rest_positions.row(b.child) - skeleton.rest_positions.row(b.joint))
                 .transpose()
                 .normalized();
  }
  std::vector<Pose> all = poses;
  all.push_back(Pose::Rest(skeleton));
  JointTransforms joints;
  SkinningTransforms world_from_rest;
  Vertices x;
  for (const Pose& pose : all) {
    ForwardKinematics(skeleton, pose, &joints);
    ComputeSkinningTransforms(skeleton, joints, &world_from_rest);
    SkinVertices(aura.weights, world_from_rest, aura.V, &x);
    for (int v = 0; v < x.rows(); ++v) {
      const int p = aura.vertex_part[v];
      const int j = BoneOfPart(p).joint;
      const Eigen::Vector3d q =
          joints.world_rotation[j].transpose() * (x.row(v).transpose() - joints.world_position[j]);
      const double t = q.dot(dir[p]);
      const double r = (q - t * dir[p]).norm();
      for (int s = (v < aura.num_skin_vertices ? 0 : 1); s < 2; ++s) {
        Extent& e = ext[p][s];
        e.r = std::max(e.r, r), e.lo = std::min(e.lo, t), e.hi = std::max(e.hi, t);
      }
    }
  }
  PartCylinders out;
  for (int p = 0; p < kNumBodyParts; ++p) {
    for (int s = 0; s < 2; ++s) {
      BoneCylinder& c = s == 0 ? out.inner[p] : out.outer[p];
      const Extent& e = ext[p][s];
      c.joint = BoneOfPart(p).joint;
      c.axis_dir_bone = dir[p];
      if (e.lo > e.hi) continue;  // part without vertices: empty cylinder
      const double end_margin = margin_m + relative_margin * (e.hi - e.lo);
      c.radius_m = e.r + margin_m + relative_margin * e.r;
      c.min_t_m = e.lo - end_margin;
      c.max_t_m = e.hi + end_margin;
    }
  }
  return out;
}

}  // namespace aura
