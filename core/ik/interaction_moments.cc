#include "core/ik/interaction_moments.h"

#include "core/ik/so3.h"

namespace aura::ik {
namespace {

// The active rotation columns of the chain lca -> root with their joints' world positions,
// deepest first (columns decrease along it: a parent precedes its children in the layout).
struct Chain {
  int size = 0;
  std::array<int, kNumJoints> col;
  std::array<Eigen::Vector3d, kNumJoints> position;
};

void ChainOf(const CharacterColumns& cols, const JointTransforms& joints, int lca, Chain* out) {
  out->size = 0;
  for (int j = lca; j >= 0; j = kJointParents[j]) {
    if (cols.rotation[j] < 0) continue;
    out->col[out->size] = cols.rotation[j];
    out->position[out->size] = joints.world_position[j];
    ++out->size;
  }
}

// tr(M) I - M.
Eigen::Matrix3d TraceMinus(const Eigen::Matrix3d& M) {
  return M.trace() * Eigen::Matrix3d::Identity() - M;
}

}  // namespace

InteractionMoments::InteractionMoments() {
  cross_.reserve(kNumJoints * kNumJoints);
  cross_index_.fill(-1);
}

void InteractionMoments::Begin() {
  for (auto& used : same_used_) used.fill(false);
  for (const CrossBucket& b : cross_) cross_index_[b.lca0 * kNumJoints + b.lca1] = -1;
  cross_.clear();
}

void InteractionMoments::Add(double w, const std::array<RigidChain, 2>& chains) {
  if (w == 0 || chains[0].lca < 0 || chains[1].lca < 0) return;
  for (int c = 0; c < 2; ++c) {
    const RigidChain& r = chains[c];
    SameBucket& b = same_[c][r.lca];
    if (!same_used_[c][r.lca]) {
      same_used_[c][r.lca] = true;
      b.S2.setZero();
      b.S1.setZero();
      b.S0 = 0;
    }
    b.S2.noalias() += (w * r.point) * r.point.transpose();
    b.S1 += (w * r.weight_sum) * r.point;
    b.S0 += w * r.weight_sum * r.weight_sum;
  }
  int& index = cross_index_[chains[0].lca * kNumJoints + chains[1].lca];
  if (index < 0) {
    index = static_cast<int>(cross_.size());
    cross_.push_back(CrossBucket{chains[0].lca, chains[1].lca, Eigen::Matrix3d::Zero(),
                                 Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), 0.0});
  }
  CrossBucket& b = cross_[index];
  const double W0 = chains[0].weight_sum, W1 = chains[1].weight_sum;
  b.S.noalias() += (w * chains[0].point) * chains[1].point.transpose();
  b.A += (w * W1) * chains[0].point;
  b.B += (w * W0) * chains[1].point;
  b.C += w * W0 * W1;
}

void InteractionMoments::Emit(const VariableLayout& layout,
                              const std::array<const JointTransforms*, 2>& joints,
                              NormalEquations* ne) const {
  Eigen::MatrixXd& H = ne->H;
  Chain chain, other;
  // One character: rotation pairs (a deeper than or equal to b) and the root translation t,
  // which precedes every rotation column of its character.
  for (int c = 0; c < 2; ++c) {
    const CharacterColumns& cols = layout.character[c];
    for (int lca = 0; lca < kNumJoints; ++lca) {
      if (!same_used_[c][lca]) continue;
      const SameBucket& m = same_[c][lca];
      ChainOf(cols, *joints[c], lca, &chain);
      for (int ia = 0; ia < chain.size; ++ia) {
        const Eigen::Vector3d& pa = chain.position[ia];
        const Eigen::Matrix3d Ma = m.S2 - m.S1 * pa.transpose();  // sum w l_b l_a^T, less p_b
        const Eigen::Vector3d va = m.S1 - m.S0 * pa;              // sum w W l_a
        for (int ib = ia; ib < chain.size; ++ib) {
          const Eigen::Vector3d& pb = chain.position[ib];
          const Eigen::Matrix3d M = Ma - pb * va.transpose();
          H.block<3, 3>(chain.col[ia], chain.col[ib]) += TraceMinus(M);
        }
        if (cols.translation >= 0) H.block<3, 3>(chain.col[ia], cols.translation) += Skew(va);
      }
      if (cols.translation >= 0) {
        H.block<3, 3>(cols.translation, cols.translation).diagonal().array() += m.S0;
      }
    }
  }
  // Across the characters: every column of character 1 follows every column of character 0,
  // so character 1's block is the row block (u) and character 0's the column block (v).
  const CharacterColumns& cols0 = layout.character[0];
  const CharacterColumns& cols1 = layout.character[1];
  for (const CrossBucket& m : cross_) {
    ChainOf(cols0, *joints[0], m.lca0, &chain);
    ChainOf(cols1, *joints[1], m.lca1, &other);
    for (int iu = 0; iu < other.size; ++iu) {
      const Eigen::Vector3d& pu = other.position[iu];
      const Eigen::Matrix3d Mu = m.S - m.A * pu.transpose();  // sum w l_v l_u^T, less p_v
      const Eigen::Vector3d vu = m.B - m.C * pu;              // sum w W0 l_u
      for (int iv = 0; iv < chain.size; ++iv) {
        const Eigen::Vector3d& pv = chain.position[iv];
        const Eigen::Matrix3d M = Mu - pv * vu.transpose();
        H.block<3, 3>(other.col[iu], chain.col[iv]) -= TraceMinus(M);
      }
      if (cols0.translation >= 0) H.block<3, 3>(other.col[iu], cols0.translation) -= Skew(vu);
    }
    if (cols1.translation >= 0) {
      for (int iv = 0; iv < chain.size; ++iv) {
        H.block<3, 3>(cols1.translation, chain.col[iv]) +=
            Skew(m.A - m.C * chain.position[iv]);
      }
      if (cols0.translation >= 0) {
        H.block<3, 3>(cols1.translation, cols0.translation).diagonal().array() -= m.C;
      }
    }
  }
}

}  // namespace aura::ik
