#pragma once
// Signed distances from a segment (a link's centre line) to primitives and to another
// segment, with the gradient with respect to both end points. At the closest points
// the gradient of the distance is the unit normal, split between the end points by the
// closest-point parameter (the envelope theorem); the tests check it against finite
// differences. Negative distances mean penetration (boxes, half-spaces); for a sphere
// and a segment pair the distance is that of the centre lines, which is never negative.
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace modsynth::geometry {

struct SegmentDistance {
  double distance = 0.0;
  Eigen::Vector3d d_a = Eigen::Vector3d::Zero();  ///< d distance / d a
  Eigen::Vector3d d_b = Eigen::Vector3d::Zero();  ///< d distance / d b
};

struct SegmentPairDistance {
  double distance = 0.0;
  Eigen::Vector3d d_a1 = Eigen::Vector3d::Zero(), d_b1 = Eigen::Vector3d::Zero();
  Eigen::Vector3d d_a2 = Eigen::Vector3d::Zero(), d_b2 = Eigen::Vector3d::Zero();
};

/// Distance from segment [a, b] to point c.
SegmentDistance segmentPoint(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c);

/// Distance between segments [a1, b1] and [a2, b2] (Ericson, Real-Time Collision
/// Detection, 5.1.9).
SegmentPairDistance segmentSegment(const Eigen::Vector3d& a1, const Eigen::Vector3d& b1, const Eigen::Vector3d& a2,
                                   const Eigen::Vector3d& b2);

/// The squared distance between the axis-aligned boxes [lo1, hi1] and [lo2, hi2] (0 when
/// they overlap). For the bounding boxes of two segments it is never more than the
/// segments' squared distance: a bound that costs a fraction of segmentSegment.
inline double boxGapSquared(const Eigen::Vector3d& lo1, const Eigen::Vector3d& hi1, const Eigen::Vector3d& lo2,
                            const Eigen::Vector3d& hi2) {
  return (lo2 - hi1).cwiseMax(lo1 - hi2).cwiseMax(0.0).squaredNorm();
}

/// Signed distance from segment [a, b] to a box with centre `center`, rotation `R`
/// (box axes in world coordinates) and half extents `half`. The signed distance of a
/// convex set is convex and piecewise simple along the segment: its minimum is at one of
/// a few critical points, found exactly.
SegmentDistance segmentBox(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& center,
                           const Eigen::Matrix3d& R, const Eigen::Vector3d& half);

/// Signed distance from segment [a, b] to the half-space z <= z0 (the ground).
SegmentDistance segmentGround(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double z0);
/// Signed distance from segment [a, b] to the half-space n . x <= offset (n a unit vector).
SegmentDistance segmentPlane(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& n,
                             double offset);

/// The frame of a cylinder or capsule on segment [a, b]: origin at its midpoint, z
/// along b - a (the URDF's and FCL's convention). `a` and `b` must differ.
Eigen::Isometry3d segmentFrame(const Eigen::Vector3d& a, const Eigen::Vector3d& b);

/// Signed distance from point p (box coordinates) to an axis-aligned box, and its gradient.
double pointBoxSigned(const Eigen::Vector3d& p, const Eigen::Vector3d& half, Eigen::Vector3d* gradient);

}  // namespace modsynth::geometry
