// The smooth implicit body: a signed-distance-like field (metres, negative inside) built from
// rounded cones, ellipsoids and rounded boxes attached to a skeleton's rest joints, blended
// with smooth minima (a few centimetres at the trunk, a few millimetres between palm and
// fingers, none between fingers, so the fingers stay separate). Its zero set is the skin of a
// built-in body; the template skin is meshed from it and every other body is projected onto
// its own instance.
#pragma once

#include <array>
#include <vector>

#include <Eigen/Core>

#include "core/body/body_shape.h"
#include "core/skeleton/skeleton.h"

namespace aura {

// How thick the soft tissue is, as scales of the average body's primitive radii across the
// bones (never along them). A global girth g maps to torso = g, limbs = 1 + 0.6 (g - 1),
// extremities (head, hands, feet) = 1 + 0.15 (g - 1): weight is gained mostly on the trunk.
struct BodyGirth {
  double torso = 1, limbs = 1, extremities = 1;
  static BodyGirth FromGlobal(double g) {
    return {g, 1 + 0.6 * (g - 1), 1 + 0.15 * (g - 1)};
  }
};

class ImplicitBody {
 public:
  // stature_unit: the stature the head and trunk are sized for (metres; the height for a
  // SkeletonForShape skeleton). sole_y: height of the soles (metres). The crown lies at
  // head joint + 0.105 * stature_unit. Shape supplies breadths and the female blend.
  ImplicitBody(const Skeleton& skeleton, const BodyShape& shape, const BodyGirth& girth,
               double stature_unit, double sole_y);
  // Primitives are referenced by pointer internally: movable, not copyable.
  ImplicitBody(const ImplicitBody&) = delete;
  ImplicitBody& operator=(const ImplicitBody&) = delete;
  ImplicitBody(ImplicitBody&&) = default;

  // Field value at p (character frame, metres): < 0 inside. Within 3 cm of the surface it is
  // the exact blend; farther away a cheaper positive/negative bound is returned.
  double Value(const Eigen::Vector3d& p) const;
  // Central-difference gradient (step 0.1 mm); about unit length near the surface.
  Eigen::Vector3d Gradient(const Eigen::Vector3d& p) const;
  // Newton projection onto the zero set from a point within a few centimetres of it.
  Eigen::Vector3d Project(const Eigen::Vector3d& p) const;
  // Preferred remeshing edge length at p relative to the trunk's (1 on the trunk, about
  // 0.25 on fingers, 0.5 on the face, hands and feet); smooth across primitives.
  double RelativeEdgeLength(const Eigen::Vector3d& p) const;
  // Unblended distance to the primitives owned by each joint (the joint whose rotation
  // moves them); +infinity for a joint with none. For skinning weights.
  void JointDistances(const Eigen::Vector3d& p, std::array<double, kNumJoints>* d) const;

  // Bounding box of the body (metres), padded by 2 cm.
  Eigen::Vector3d BoxMin() const { return box_min_; }
  Eigen::Vector3d BoxMax() const { return box_max_; }

  struct Primitive {
    enum Kind { kRoundCone, kEllipsoid, kRoundBox } kind;
    int joint;
    Eigen::Vector3d a, b;  // cone ends, or centre (a) for ellipsoid / box
    double ra = 0, rb = 0;  // cone radii, or box rounding (ra)
    Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();  // local-from-world rows
    Eigen::Vector3d r = Eigen::Vector3d::Zero();         // semi-axes / half extents
    double blend = 0;  // smooth-min radius with what precedes it in its part, metres
    double edge = 1;   // relative edge length
    // Bounding sphere (set by Part::Seal) for LowerBound.
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    double bound = 0, bound_scale = 1;
    double Value(const Eigen::Vector3d& p) const;
    double BoundRadius() const;
    // A value <= Value(p) from the bounding sphere alone (one norm): the smooth-min chains
    // skip a primitive that provably cannot change their result.
    double LowerBound(const Eigen::Vector3d& p) const { return ((p - centre).norm() - bound) * bound_scale; }
  };
  // A chain of primitives combined left to right with their blend radii, with a bounding
  // sphere for culling.
  struct Part {
    std::vector<Primitive> prims;
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    double radius = 0;
    void Seal();
    double Value(const Eigen::Vector3d& p) const;
  };
  struct Hand {
    Part palm;
    std::array<Part, 5> fingers;  // index, middle, pinky, ring, thumb
    std::array<double, 5> web;    // smooth-min radius finger -> palm
    Part bound;                   // all of the above, only for the bounding sphere
    double Value(const Eigen::Vector3d& p) const;
  };

 private:
  // The flat list of every primitive (all_) and the padded bounding box, once the parts are
  // built.
  void IndexPrimitives();

  Part core_;
  std::array<Part, 2> legs_, arms_;  // left, right
  std::array<Hand, 2> hands_;
  double sole_y_ = 0, hip_blend_ = 0, shoulder_blend_ = 0, wrist_blend_ = 0;
  std::vector<const Primitive*> all_;
  Eigen::Vector3d box_min_, box_max_;
};

}  // namespace aura
