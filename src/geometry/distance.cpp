#include "modsynth/geometry/distance.hpp"

#include <algorithm>
#include <array>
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
  // In the box frame x(u) = la + u dir. The signed distance f(u) is convex, and piecewise
  // simple: where x is outside, the root of a sum of squares over the axes it is outside
  // of (constant on each interval between the crossings x_i = +-h_i); inside, the max of
  // the linear functions |x_i| - h_i. So its minimum on [0, 1] is at an end, a crossing,
  // a sign change x_i = 0, the stationary point of a quadratic piece, or where two
  // depths are equal: evaluate those and keep the least. Exact, with ~30 evaluations,
  // at most 9 for a segment that stays outside (the last two kinds are inside the box).
  const Eigen::Vector3d la = R.transpose() * (a - center), lb = R.transpose() * (b - center);
  const Eigen::Vector3d dir = lb - la;
  std::array<double, 48> cand{};
  int n = 0;
  cand[n++] = 0.0;
  cand[n++] = 1.0;
  std::array<double, 16> cuts{};  // the crossings (at most 6), sorted below, with the two ends
  int m = 0;
  cuts[m++] = 0.0;
  cuts[m++] = 1.0;
  // The part of [0, 1] inside the box (clipped slab by slab): the inside candidates
  // matter only when it is not empty, and most segments stay outside.
  double in_lo = 0.0, in_hi = 1.0;
  for (int i = 0; i < 3; ++i) {
    if (std::abs(dir[i]) < 1e-300) {
      if (std::abs(la[i]) > half[i]) in_lo = 1.0, in_hi = 0.0;
      continue;
    }
    double u0 = (-half[i] - la[i]) / dir[i], u1 = (half[i] - la[i]) / dir[i];
    if (u0 > u1) std::swap(u0, u1);
    in_lo = std::max(in_lo, u0);
    in_hi = std::min(in_hi, u1);
    if (u0 > 0.0 && u0 < 1.0) cand[n++] = u0, cuts[m++] = u0;
    if (u1 > 0.0 && u1 < 1.0) cand[n++] = u1, cuts[m++] = u1;
  }
  const bool enters = in_lo <= in_hi;
  std::sort(cuts.begin(), cuts.begin() + m);
  for (int k = 0; k + 1 < m; ++k) {  // the quadratic piece of each interval
    const double mid = 0.5 * (cuts[k] + cuts[k + 1]);
    double num = 0.0, den = 0.0;
    for (int i = 0; i < 3; ++i) {
      const double x = la[i] + mid * dir[i];
      if (std::abs(x) <= half[i]) continue;
      const double s = x < 0.0 ? -1.0 : 1.0;
      num += (s * half[i] - la[i]) * dir[i];
      den += dir[i] * dir[i];
    }
    if (den > 0.0) cand[n++] = std::clamp(num / den, cuts[k], cuts[k + 1]);
  }
  if (enters) {
    for (int i = 0; i < 3; ++i)  // a sign change x_i = 0
      if (std::abs(dir[i]) >= 1e-300) cand[n++] = -la[i] / dir[i];
    for (int i = 0; i < 3; ++i)  // equal depths inside: s_i x_i - h_i = s_j x_j - h_j
      for (int j = i + 1; j < 3; ++j)
        for (const double si : {-1.0, 1.0})
          for (const double sj : {-1.0, 1.0}) {
            const double den = si * dir[i] - sj * dir[j];
            if (std::abs(den) > 1e-300) cand[n++] = (half[i] - half[j] - si * la[i] + sj * la[j]) / den;
          }
  }
  double u = 0.0, best = INFINITY;
  for (int k = 0; k < n; ++k) {
    const double c = cand[k];
    if (!(c >= 0.0 && c <= 1.0)) continue;
    const double f = pointBoxSigned(la + c * dir, half, nullptr);
    if (f < best) best = f, u = c;
  }
  Eigen::Vector3d grad_local;
  SegmentDistance out;
  out.distance = pointBoxSigned(la + u * dir, half, &grad_local);
  const Eigen::Vector3d nrm = R * grad_local;
  out.d_a = (1.0 - u) * nrm;
  out.d_b = u * nrm;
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

SegmentDistance segmentPlane(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& n,
                             double offset) {
  SegmentDistance out;
  const double ha = n.dot(a) - offset, hb = n.dot(b) - offset;
  if (ha <= hb) {
    out.distance = ha;
    out.d_a = n;
  } else {
    out.distance = hb;
    out.d_b = n;
  }
  return out;
}

}  // namespace modsynth::geometry
