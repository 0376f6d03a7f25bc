#include "modsynth/geometry/distance.hpp"

#include <algorithm>
#include <cmath>

namespace modsynth::geometry {
namespace {

// The unit vector along v, or a fixed axis when v vanishes (a touching contact has no
// normal; any unit vector is a valid subgradient there).
Eigen::Vector3d unitOr(const Eigen::Vector3d& v, double n) {
  return n > 1e-12 ? Eigen::Vector3d(v / n) : Eigen::Vector3d::UnitZ();
}

double clamp01(double u) { return std::min(1.0, std::max(0.0, u)); }

}  // namespace

SegmentDistance segmentPoint(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const Eigen::Vector3d ab = b - a;
  const double L = ab.squaredNorm();
  const double u = L < 1e-24 ? 0.0 : clamp01((c - a).dot(ab) / L);
  const Eigen::Vector3d diff = a + u * ab - c;
  SegmentDistance out;
  out.distance = diff.norm();
  const Eigen::Vector3d n = unitOr(diff, out.distance);
  out.d_a = (1.0 - u) * n;
  out.d_b = u * n;
  return out;
}

SegmentPairDistance segmentSegment(const Eigen::Vector3d& a1, const Eigen::Vector3d& b1, const Eigen::Vector3d& a2,
                                   const Eigen::Vector3d& b2) {
  const Eigen::Vector3d d1 = b1 - a1, d2 = b2 - a2, r = a1 - a2;
  const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
  constexpr double eps = 1e-24;
  double s = 0.0, t = 0.0;
  if (a <= eps && e <= eps) {
    s = t = 0.0;
  } else if (a <= eps) {
    t = clamp01(f / e);
  } else {
    const double c = d1.dot(r);
    if (e <= eps) {
      s = clamp01(-c / a);
    } else {
      const double b = d1.dot(d2);
      const double denom = a * e - b * b;
      s = denom > eps ? clamp01((b * f - c * e) / denom) : 0.0;
      t = (b * s + f) / e;
      if (t < 0.0) {
        t = 0.0;
        s = clamp01(-c / a);
      } else if (t > 1.0) {
        t = 1.0;
        s = clamp01((b - c) / a);
      }
    }
  }
  const Eigen::Vector3d diff = (a1 + s * d1) - (a2 + t * d2);
  SegmentPairDistance out;
  out.distance = diff.norm();
  const Eigen::Vector3d n = unitOr(diff, out.distance);
  out.d_a1 = (1.0 - s) * n;
  out.d_b1 = s * n;
  out.d_a2 = -(1.0 - t) * n;
  out.d_b2 = -t * n;
  return out;
}

double pointBoxSigned(const Eigen::Vector3d& p, const Eigen::Vector3d& half, Eigen::Vector3d* gradient) {
  const Eigen::Vector3d q = p.cwiseAbs() - half;
  const Eigen::Vector3d outside = q.cwiseMax(0.0);
  const double out_norm = outside.norm();
  int k = 0;
  const double inside = std::min(q.maxCoeff(&k), 0.0);
  if (gradient) {
    const Eigen::Vector3d sign = p.unaryExpr([](double v) { return v < 0.0 ? -1.0 : 1.0; });
    if (out_norm > 0.0)
      *gradient = outside.cwiseProduct(sign) / out_norm;
    else
      *gradient = Eigen::Vector3d::Unit(k) * sign[k];
  }
  return out_norm + inside;
}

SegmentDistance segmentBox(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& center,
                           const Eigen::Matrix3d& R, const Eigen::Vector3d& half) {
  const Eigen::Vector3d la = R.transpose() * (a - center), lb = R.transpose() * (b - center);
  auto f = [&](double u) { return pointBoxSigned(la + u * (lb - la), half, nullptr); };
  // Golden-section search of a convex function on [0, 1]; 40 steps shrink it to 1e-8.
  constexpr double g = 0.6180339887498949;
  double lo = 0.0, hi = 1.0;
  double x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo);
  double f1 = f(x1), f2 = f(x2);
  for (int it = 0; it < 40; ++it) {
    if (f1 <= f2) {
      hi = x2; x2 = x1; f2 = f1; x1 = hi - g * (hi - lo); f1 = f(x1);
    } else {
      lo = x1; x1 = x2; f1 = f2; x2 = lo + g * (hi - lo); f2 = f(x2);
    }
  }
  double u = 0.5 * (lo + hi);
  // The ends are candidates too (the minimum of a monotone piece sits on an end).
  const double fu = f(u), f0 = f(0.0), f1e = f(1.0);
  if (f0 <= fu && f0 <= f1e) u = 0.0;
  else if (f1e < fu && f1e < f0) u = 1.0;
  Eigen::Vector3d grad_local;
  SegmentDistance out;
  out.distance = pointBoxSigned(la + u * (lb - la), half, &grad_local);
  const Eigen::Vector3d n = R * grad_local;
  out.d_a = (1.0 - u) * n;
  out.d_b = u * n;
  return out;
}

Eigen::Isometry3d segmentFrame(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = 0.5 * (a + b);
  T.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), (b - a).normalized()).toRotationMatrix();
  return T;
}

SegmentDistance segmentGround(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double z0) {
  SegmentDistance out;
  if (a.z() <= b.z()) {
    out.distance = a.z() - z0;
    out.d_a = Eigen::Vector3d::UnitZ();
  } else {
    out.distance = b.z() - z0;
    out.d_b = Eigen::Vector3d::UnitZ();
  }
  return out;
}

}  // namespace modsynth::geometry
