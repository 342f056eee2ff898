#include "tests/collision/test_characters.h"

#include <array>

#include "core/aura/body_parts.h"
#include "core/geometry/tetrahedron.h"

namespace aura::testing_collision {
namespace {

Eigen::Vector3d Row(const Vertices& V, int i) { return V.row(i).transpose(); }

}  // namespace

CharacterModel MakeCharacter(Vertices V, std::vector<Eigen::Vector4i> tets, int num_skin,
                             Eigen::VectorXd sd, const std::vector<int>& joint_of_vertex) {
  CharacterModel m;
  m.body.name = "test";
  m.body.skeleton = TestSkeleton();
  m.body.skin.V = V.topRows(num_skin);
  AuraMesh& a = m.aura;
  a.V = std::move(V);
  a.num_skin_vertices = num_skin;
  a.T.resize(static_cast<Eigen::Index>(tets.size()), 4);
  for (std::size_t t = 0; t < tets.size(); ++t) a.T.row(static_cast<Eigen::Index>(t)) = tets[t];
  a.rest_signed_distance = std::move(sd);
  a.weights.Resize(a.NumVertices());
  a.weights.joints.setZero();
  a.weights.weights.setZero();
  for (int v = 0; v < a.NumVertices(); ++v) {
    a.weights.joints(v, 0) = joint_of_vertex[v];
    a.weights.weights(v, 0) = 1.0;
  }
  m.body.weights.Resize(num_skin);  // the aura's first rows, as the AuraMesh contract says
  for (int v = 0; v < num_skin; ++v) {
    m.body.weights.joints.row(v) = a.weights.joints.row(v);
    m.body.weights.weights.row(v) = a.weights.weights.row(v);
  }
  a.vertex_part = VertexParts(a.weights);
  a.tet_part = TetParts(a.T, a.vertex_part);
  m.aura_offset_m = a.rest_signed_distance.maxCoeff();
  m.cylinders = ComputePartCylinders(m.body.skeleton, a, {}, 0.02);
  return m;
}

Skeleton TestSkeleton() {
  Skeleton s;
  for (int j = 1; j < kNumJoints; ++j) {
    s.rest_positions.row(j) =
        s.rest_positions.row(kJointParents[j]) + Eigen::RowVector3d(0, 0.1, 0);
  }
  s.rest_positions.row(kLeftWrist) << 0.9, 0, 0;
  s.rest_positions.row(kLeftMiddle1) << 1.1, 0, 0;
  return s;
}

std::vector<Eigen::Vector4i> KuhnTets(const std::array<int, 8>& c, const Vertices& V) {
  static constexpr std::array<std::array<int, 3>, 6> kAxisOrders = {
      {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}}};
  std::vector<Eigen::Vector4i> out;
  for (const auto& order : kAxisOrders) {
    const int b1 = 1 << order[0], b2 = b1 | (1 << order[1]);
    Eigen::Vector4i t(c[0], c[b1], c[b2], c[7]);
    if (SignedVolume(Row(V, t[0]), Row(V, t[1]), Row(V, t[2]), Row(V, t[3])) < 0) {
      std::swap(t[2], t[3]);
    }
    out.push_back(t);
  }
  return out;
}

CharacterModel MakeBoxCharacter(const std::vector<TestBox>& boxes) {
  const int nb = static_cast<int>(boxes.size());
  Vertices V(12 * nb, 3);
  Eigen::VectorXd sd = Eigen::VectorXd::Zero(12 * nb);
  std::vector<int> joint(12 * nb);
  for (int b = 0; b < nb; ++b) {
    const TestBox& box = boxes[b];
    const double h = box.half_size_m;
    for (int c = 0; c < 8; ++c) {
      const Eigen::Vector3d corner((c & 1) ? h : -h, (c & 2) ? h : -h, (c & 4) ? h : -h);
      V.row(8 * b + c) = (box.center + corner).transpose();
      joint[8 * b + c] = box.joint;
    }
    for (int c = 0; c < 4; ++c) {  // (i, k) bits of the raised top-face corners
      const int o = 8 * nb + 4 * b + c;
      const Eigen::Vector3d corner((c & 1) ? h : -h, h + box.aura_thickness_m, (c & 2) ? h : -h);
      V.row(o) = (box.center + corner).transpose();
      sd[o] = box.aura_thickness_m;
      joint[o] = box.joint;
    }
  }
  std::vector<Eigen::Vector4i> tets;
  for (int b = 0; b < nb; ++b) {
    std::array<int, 8> c;
    for (int i = 0; i < 2; ++i) {
      for (int k = 0; k < 2; ++k) {
        c[i + 4 * k] = 8 * b + i + 2 + 4 * k;           // skin top face: y bit 1 of the cube
        c[i + 2 + 4 * k] = 8 * nb + 4 * b + i + 2 * k;  // outer vertex above it
      }
    }
    for (const Eigen::Vector4i& t : KuhnTets(c, V)) tets.push_back(t);
  }
  return MakeCharacter(std::move(V), std::move(tets), 8 * nb, std::move(sd), joint);
}

CharacterModel MakeSlabCharacter(int n, int layers, double spacing_m) {
  const int side = n + 1;
  const auto index = [&](int i, int y, int k) { return y * side * side + k * side + i; };
  const int nv = side * side * (layers + 1);
  Vertices V(nv, 3);
  Eigen::VectorXd sd(nv);
  for (int y = 0; y <= layers; ++y) {
    for (int k = 0; k < side; ++k) {
      for (int i = 0; i < side; ++i) {
        V.row(index(i, y, k)) << i * spacing_m, y * spacing_m, k * spacing_m;
        sd[index(i, y, k)] = y * spacing_m;
      }
    }
  }
  std::vector<Eigen::Vector4i> tets;
  tets.reserve(static_cast<std::size_t>(6 * n * n * layers));
  for (int y = 0; y < layers; ++y) {
    for (int k = 0; k < n; ++k) {
      for (int i = 0; i < n; ++i) {
        std::array<int, 8> c;
        for (int bit = 0; bit < 8; ++bit) {
          c[bit] = index(i + (bit & 1), y + ((bit >> 1) & 1), k + ((bit >> 2) & 1));
        }
        for (const Eigen::Vector4i& t : KuhnTets(c, V)) tets.push_back(t);
      }
    }
  }
  return MakeCharacter(std::move(V), std::move(tets), side * side, std::move(sd),
                       std::vector<int>(nv, kPelvis));
}

}  // namespace aura::testing_collision
