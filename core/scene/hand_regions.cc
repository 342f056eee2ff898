#include "core/scene/hand_regions.h"

#include <algorithm>
#include <cmath>

#include "core/body/proportions.h"

namespace aura::scene {
namespace {

using V3 = Eigen::Vector3d;

bool IsHandJoint(int j, bool left) {
  const int wrist = left ? kLeftWrist : kRightWrist;
  return j == wrist || kJointParents[j] == wrist ||
         (j >= kLeftIndex1 && ((left && j <= kLeftThumb3) || (!left && j >= kRightIndex1)));
}
bool IsThumbJoint(int j) {
  return (j >= kLeftThumb1 && j <= kLeftThumb3) || (j >= kRightThumb1 && j <= kRightThumb3);
}
bool IsProximalOrPalm(int j, bool left) {
  const int wrist = left ? kLeftWrist : kRightWrist;
  return j == wrist || (kJointParents[j] == wrist && !IsThumbJoint(j));
}

// Farthest-point subsample of `candidates` (sorted by distance to the centre, centre first)
// in the contact plane, keeping the centre first.
std::vector<int> Spread(const std::vector<int>& candidates, const std::vector<Eigen::Vector2d>& xy,
                        int count) {
  std::vector<int> chosen = {0};
  std::vector<double> d(candidates.size(), 1e30);
  while (static_cast<int>(chosen.size()) < std::min<int>(count, candidates.size())) {
    int best = -1;
    for (size_t i = 0; i < candidates.size(); ++i) {
      d[i] = std::min(d[i], (xy[i] - xy[chosen.back()]).norm());
      if (best < 0 || d[i] > d[best]) best = static_cast<int>(i);
    }
    chosen.push_back(best);
  }
  return chosen;
}

}  // namespace

Vertices VertexNormals(const TriMesh& mesh) {
  Vertices N = Vertices::Zero(mesh.V.rows(), 3);
  for (int f = 0; f < mesh.F.rows(); ++f) {
    const V3 a = mesh.V.row(mesh.F(f, 0)), b = mesh.V.row(mesh.F(f, 1)),
             c = mesh.V.row(mesh.F(f, 2));
    const V3 n = (b - a).cross(c - a);  // length = twice the area
    for (int k = 0; k < 3; ++k) N.row(mesh.F(f, k)) += n.transpose();
  }
  for (int v = 0; v < N.rows(); ++v) N.row(v).normalize();
  return N;
}

V3 SkinnedVertex(const CharacterModel& model, const SkinningTransforms& world_from_rest, int v) {
  const SkinWeights& w = model.body.weights;
  const V3 rest = model.body.skin.V.row(v);
  V3 x = V3::Zero();
  for (int k = 0; k < SkinWeights::kMaxInfluences; ++k) {
    if (w.weights(v, k) > 0) x += w.weights(v, k) * (world_from_rest[w.joints(v, k)] * rest);
  }
  return x;
}

HandPatch PickHandPatch(const CharacterModel& model, bool left, HandRegion region,
                        const Pose& hand_pose) {
  const Skeleton& skel = model.body.skeleton;
  const HandFrame hf = HandFrameOf(skel, left);
  const int wrist = left ? kLeftWrist : kRightWrist;
  HandPatch patch;
  patch.left = left;
  patch.region = region;
  const V3 c = region == HandRegion::kPalm ? hf.n : hf.u;
  const V3 t1 = region == HandRegion::kPalm ? hf.u : hf.n;
  patch.contact_frame.col(0) = t1;
  patch.contact_frame.col(1) = c.cross(t1);
  patch.contact_frame.col(2) = c;

  // Hand shape: the pose's finger rotations on a rest-oriented arm.
  Pose shape = Pose::Rest(skel);
  for (int j = kLeftIndex1; j < kNumJoints; ++j)
    shape.local_rotations[j] = hand_pose.local_rotations[j];
  JointTransforms joints;
  SkinningTransforms world_from_rest;
  ForwardKinematics(skel, shape, &joints);
  ComputeSkinningTransforms(skel, joints, &world_from_rest);
  const Vertices normals = VertexNormals(model.body.skin);
  const V3 wrist_pos = joints.world_position[wrist];
  const Eigen::Matrix3d wrist_rot = joints.world_rotation[wrist];

  std::vector<int> cand;
  std::vector<V3> offset;  // wrist frame
  for (int v = 0; v < model.body.skin.V.rows(); ++v) {
    const int j = model.body.weights.DominantJoint(v);
    if (!IsHandJoint(j, left) || IsThumbJoint(j)) continue;
    const V3 o = wrist_rot.transpose() * (SkinnedVertex(model, world_from_rest, v) - wrist_pos);
    if (region == HandRegion::kPalm) {
      const V3 n_rest = normals.row(v);
      if (!IsProximalOrPalm(j, left) || o.dot(hf.n) <= 0 || n_rest.dot(hf.n) < 0.5) continue;
    }
    cand.push_back(v);
    offset.push_back(o);
  }
  // Centre: palm middle (as the body model places the palm box) or the fist's front.
  int centre = 0;
  double front = -1e30;
  for (size_t i = 0; i < cand.size(); ++i) front = std::max(front, offset[i].dot(c));
  auto score = [&](size_t i) {
    const V3& o = offset[i];
    if (region == HandRegion::kPalm) {
      return std::pow(o.dot(hf.u) - 0.42 * hf.length, 2) +
             std::pow(o.dot(hf.s) + 0.03 * hf.length, 2);
    }
    return std::pow(std::max(0.0, front - o.dot(c)), 2) * 16 + std::pow(o.dot(hf.s), 2);
  };
  for (size_t i = 1; i < cand.size(); ++i) {
    if (score(i) < score(centre)) centre = static_cast<int>(i);
  }
  const V3 oc = offset[centre];
  patch.centre_offset = oc;

  // Region and patch: within reach of the centre on the region's surface.
  const double patch_r = region == HandRegion::kPalm ? 0.025 : 0.03;
  const double region_r = region == HandRegion::kPalm ? 0.045 : 0.045;
  std::vector<std::pair<double, int>> near;
  for (size_t i = 0; i < cand.size(); ++i) {
    const V3 d = offset[i] - oc;
    const double in_plane =
        std::hypot(d.dot(patch.contact_frame.col(0)), d.dot(patch.contact_frame.col(1)));
    const bool on_front = region == HandRegion::kPalm || offset[i].dot(c) >= front - 0.012;
    if (!on_front || in_plane > region_r) continue;
    patch.region_vertices.push_back(cand[i]);
    if (in_plane <= patch_r && (region == HandRegion::kPalm || offset[i].dot(c) >= front - 0.006)) {
      near.push_back({i == static_cast<size_t>(centre) ? -1.0 : in_plane, static_cast<int>(i)});
    }
  }
  std::sort(near.begin(), near.end());
  std::vector<int> ids;
  std::vector<Eigen::Vector2d> xy;
  for (const auto& [dist, i] : near) {
    ids.push_back(cand[i]);
    const V3 d = offset[i] - oc;
    xy.emplace_back(d.dot(patch.contact_frame.col(0)), d.dot(patch.contact_frame.col(1)));
  }
  for (int k : Spread(ids, xy, kMaxPatchVertices)) {
    patch.vertices.push_back(ids[k]);
    patch.offsets.push_back(xy[k]);
  }
  return patch;
}

}  // namespace aura::scene
