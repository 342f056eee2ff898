// Folding a source rig's skin weights onto the canonical 52 joints.
//
// Every source joint sends its weight to a canonical joint: its own if the joint map lists
// it, else that of its nearest mapped ancestor, else (a root above the mapped pelvis, say)
// the canonical root, pelvis. So a mapped joint collects the weight of all its unmapped
// descendants: MakeHuman's face bones land in head, twist bones in shoulder/elbow/hip/knee.
// The folded dense weights are then cut to four influences by SparsifyWeights.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "core/skinning/skin_weights.h"

namespace aura {

// source_parents: parent of each source joint, -1 for roots (parents need not precede
// children, but must form a forest). canonical_of_source: from JointMapping, -1 unmapped.
// Returns the canonical joint receiving each source joint's weight (0..51).
std::vector<int> FoldTargets(const std::vector<int>& source_parents,
                             const std::vector<int>& canonical_of_source);

// Per-vertex source influences: #V x K joint indices into the source rig and #V x K weights
// (any K, e.g. 4 per glTF JOINTS_n/WEIGHTS_n set). Returns #V x 52 dense folded weights, each
// row renormalised to sum 1 (rows with no weight are left zero).
Eigen::MatrixXd FoldDenseWeights(const Eigen::MatrixXi& source_joints,
                                 const Eigen::MatrixXd& source_weights,
                                 const std::vector<int>& fold_target);

// The source joints that carry weight but are unmapped, as (source joint, canonical target),
// for the import report.
struct FoldedJoint {
  int source_joint = -1;
  int canonical_joint = 0;
  double total_weight = 0;  // summed over vertices
};
std::vector<FoldedJoint> FoldedJoints(const Eigen::MatrixXi& source_joints,
                                      const Eigen::MatrixXd& source_weights,
                                      const std::vector<int>& canonical_of_source,
                                      const std::vector<int>& fold_target);

}  // namespace aura
