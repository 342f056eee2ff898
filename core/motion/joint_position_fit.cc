#include "core/motion/joint_position_fit.h"

#include <Eigen/SVD>
#include <cmath>

namespace aura {
namespace {

Eigen::Matrix3d Skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d m;
  m << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return m;
}

bool IsStrictAncestor(int ancestor, int joint) {
  for (int j = kJointParents[joint]; j >= 0; j = kJointParents[j]) {
    if (j == ancestor) return true;
  }
  return false;
}

// Joints whose observed positions fix the trunk's orientation on a cold start.
constexpr int kTorso[] = {kPelvis, kLeftHip,    kRightHip,    kSpine1,       kSpine2,       kSpine3,
                          kNeck,   kLeftCollar, kRightCollar, kLeftShoulder, kRightShoulder};

}  // namespace

absl::StatusOr<JointPositionFitter> JointPositionFitter::Create(const PositionLayout& layout,
                                                                const Skeleton& skeleton,
                                                                const PositionFitOptions& options) {
  if (layout.canonical.size() != layout.joint_names.size()) {
    return absl::InvalidArgumentError("layout names and canonical joints differ in count");
  }
  if (options.max_iterations < 1 || options.first_frame_iterations < 1 ||
      !(options.prior_weight >= 0)) {
    return absl::InvalidArgumentError("position fit: iterations must be >= 1, prior weight >= 0");
  }
  JointPositionFitter f;
  f.skeleton_ = skeleton;
  f.options_ = options;
  f.rig_canonical_ = layout.canonical;
  std::array<bool, kNumJoints> active{};
  int observed = 0;
  for (int c : layout.canonical) {
    if (c < 0 || c >= kNumJoints) continue;
    ++observed;
    for (int a = kJointParents[c]; a >= 0; a = kJointParents[a]) active[a] = true;
  }
  if (observed == 0) return absl::InvalidArgumentError("layout observes no canonical joint");
  active[kPelvis] = true;
  f.column_.fill(-1);
  int n = 3;
  for (int j = 0; j < kNumJoints; ++j) {
    if (!active[j]) continue;
    f.active_.push_back(j);
    f.column_[j] = n;
    n += 3;
  }
  const int m =
      3 * static_cast<int>(layout.canonical.size()) + 3 * static_cast<int>(f.active_.size());
  f.J_.setZero(m, n);
  f.r_.setZero(m);
  f.normal_.H.setZero(n, n);
  f.normal_.g.setZero(n);
  f.lm_.Resize(n);
  return f;
}

// Fit's current pose and frame as seen by SolveLevenbergMarquardt. On a cold start the prior
// is re-anchored at every accepted iterate (see the header).
class JointPositionFitter::LmProblem {
 public:
  LmProblem(JointPositionFitter* fitter, const JointPositionFrame& x, bool cold)
      : fitter_(fitter), x_(x), cold_(cold) {}

  double Linearize(DenseNormalEquations* ne) {
    const double cost = fitter_->Residuals(fitter_->pose_, x_, true);
    ne->H.noalias() = fitter_->J_.transpose() * fitter_->J_;
    ne->g.noalias() = fitter_->J_.transpose() * fitter_->r_;
    return cost;
  }
  double TrialCost(const Eigen::VectorXd& delta) {
    fitter_->trial_ = fitter_->pose_;
    fitter_->ApplyStep(delta, &fitter_->trial_);
    return fitter_->Residuals(fitter_->trial_, x_, false);
  }
  void AcceptTrial() {
    fitter_->pose_ = fitter_->trial_;
    // No previous frame to lean on: the prior follows the iterate, i.e. acts as damping
    // only, so it cannot bias the first fit toward the rough cold-start guess.
    if (cold_) fitter_->previous_ = fitter_->pose_;
  }

 private:
  JointPositionFitter* fitter_;
  const JointPositionFrame& x_;
  bool cold_;
};

double JointPositionFitter::Residuals(const Pose& pose, const JointPositionFrame& x,
                                      bool with_jacobian) {
  ForwardKinematics(skeleton_, pose, &fk_);
  if (with_jacobian) J_.setZero();
  int row = 0;
  for (size_t i = 0; i < rig_canonical_.size(); ++i, row += 3) {
    const int c = rig_canonical_[i];
    const Eigen::Vector3d target = x.row(i).transpose();
    if (c < 0 || !target.allFinite()) {
      r_.segment<3>(row).setZero();
      continue;
    }
    const Eigen::Vector3d& p = fk_.world_position[c];
    r_.segment<3>(row) = p - target;
    if (!with_jacobian) continue;
    J_.block<3, 3>(row, 0).setIdentity();
    for (int a : active_) {
      if (!IsStrictAncestor(a, c)) continue;
      J_.block<3, 3>(row, column_[a]).noalias() =
          -Skew(p - fk_.world_position[a]) * fk_.world_rotation[a];
    }
  }
  const double w = options_.prior_weight;
  for (int a : active_) {
    const Eigen::AngleAxisd d(previous_.local_rotations[a].conjugate() * pose.local_rotations[a]);
    r_.segment<3>(row) = w * d.angle() * d.axis();
    if (with_jacobian) J_.block<3, 3>(row, column_[a]).diagonal().setConstant(w);
    row += 3;
  }
  return r_.squaredNorm();
}

void JointPositionFitter::ApplyStep(const Eigen::VectorXd& delta, Pose* pose) const {
  pose->root_position += delta.head<3>();
  for (int a : active_) {
    const Eigen::Vector3d v = delta.segment<3>(column_[a]);
    const double angle = v.norm();
    if (angle == 0) continue;
    pose->local_rotations[a] =
        (pose->local_rotations[a] * Eigen::Quaterniond(Eigen::AngleAxisd(angle, v / angle)))
            .normalized();
  }
}

void JointPositionFitter::ColdStart(const JointPositionFrame& x) {
  std::array<int, kNumJoints> seen;
  seen.fill(-1);
  for (size_t i = 0; i < rig_canonical_.size(); ++i) {
    const int c = rig_canonical_[i];
    if (c >= 0 && seen[c] < 0 && x.row(i).allFinite()) seen[c] = static_cast<int>(i);
  }
  pose_ = Pose();
  // Root: Kabsch fit of the observed torso (rest, pelvis-relative) onto the observations.
  Eigen::Vector3d rest_mean = Eigen::Vector3d::Zero(), obs_mean = Eigen::Vector3d::Zero();
  int count = 0;
  for (int j : kTorso) {
    if (seen[j] < 0) continue;
    rest_mean += skeleton_.rest_positions.row(j).transpose();
    obs_mean += x.row(seen[j]).transpose();
    ++count;
  }
  Eigen::Matrix3d root = Eigen::Matrix3d::Identity();
  if (count >= 3) {
    rest_mean /= count;
    obs_mean /= count;
    Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
    for (int j : kTorso) {
      if (seen[j] < 0) continue;
      cov += (skeleton_.rest_positions.row(j).transpose() - rest_mean) *
             (x.row(seen[j]).transpose() - obs_mean).transpose();
    }
    Eigen::JacobiSVD<Eigen::Matrix3d> svd(cov, Eigen::ComputeFullU | Eigen::ComputeFullV);
    Eigen::Matrix3d fix = Eigen::Matrix3d::Identity();
    fix(2, 2) = (svd.matrixV() * svd.matrixU().transpose()).determinant() < 0 ? -1 : 1;
    root = svd.matrixV() * fix * svd.matrixU().transpose();
  } else if (count > 0) {
    rest_mean /= count;
    obs_mean /= count;
  }
  pose_.local_rotations[kPelvis] = Eigen::Quaterniond(root);
  pose_.root_position =
      obs_mean - root * (rest_mean - skeleton_.rest_positions.row(kPelvis).transpose());
  // Each active joint's bone turned onto its first observed descendant, parents first.
  for (int a : active_) {
    if (a == kPelvis) continue;
    int k = -1;
    for (int c = a + 1; c < kNumJoints && k < 0; ++c) {
      if (seen[c] >= 0 && IsStrictAncestor(a, c)) k = c;
    }
    if (k < 0) continue;
    ForwardKinematics(skeleton_, pose_, &fk_);
    const Eigen::Vector3d now = fk_.world_position[k] - fk_.world_position[a];
    const Eigen::Vector3d want = x.row(seen[k]).transpose() - fk_.world_position[a];
    if (now.norm() < 1e-9 || want.norm() < 1e-9) continue;
    const Eigen::Quaterniond turn = Eigen::Quaterniond::FromTwoVectors(now, want);
    const Eigen::Quaterniond parent(fk_.world_rotation[kJointParents[a]]);
    const Eigen::Quaterniond world(fk_.world_rotation[a]);
    pose_.local_rotations[a] = (parent.conjugate() * turn * world).normalized();
  }
  previous_ = pose_;
}

PositionFitReport JointPositionFitter::Fit(const JointPositionFrame& x, Pose* pose) {
  PositionFitReport report;
  for (size_t i = 0; i < rig_canonical_.size() && i < static_cast<size_t>(x.rows()); ++i) {
    if (rig_canonical_[i] >= 0 && x.row(i).allFinite()) ++report.observed;
  }
  if (report.observed < 3 || x.rows() != static_cast<Eigen::Index>(rig_canonical_.size())) {
    if (warm_) *pose = pose_;
    return report;
  }
  const bool cold = !warm_;
  if (cold) ColdStart(x);
  previous_ = pose_;
  ik::LmOptions lm;
  lm.max_iterations = cold ? options_.first_frame_iterations : options_.max_iterations;
  lm.step_tolerance = options_.step_tolerance;
  lm.function_tolerance = 0;  // as many iterations as the frame allows
  LmProblem problem(this, x, cold);
  report.iterations = ik::SolveLevenbergMarquardt(lm, &problem, &normal_, &lm_).iterations;
  // The solver's last evaluation may have been a rejected trial: the figures are the pose's.
  ForwardKinematics(skeleton_, pose_, &fk_);
  double sum = 0;
  for (size_t i = 0; i < rig_canonical_.size(); ++i) {
    const int c = rig_canonical_[i];
    if (c >= 0 && x.row(i).allFinite()) {
      sum += (fk_.world_position[c] - x.row(i).transpose()).squaredNorm();
    }
  }
  report.rms_error_m = std::sqrt(sum / report.observed);
  warm_ = true;
  *pose = pose_;
  return report;
}

}  // namespace aura
