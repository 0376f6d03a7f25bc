#include "modsynth/geometry/signed_distance_field.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>

namespace modsynth::geometry {

SignedDistanceField::SignedDistanceField(const MeshGeometry& mesh, int cells, const std::atomic<bool>* stop) {
  const Eigen::Vector3d lo = mesh.mesh().lo, hi = mesh.mesh().hi;

  // Padding of at least 0.1 m: clearance rows query within a few centimetres of the
  // mesh, which stays inside the grid; beyond it the bounding box stands in.
  const double extent = std::max((hi - lo).maxCoeff(), 1e-3);
  const double pad = std::max(0.1, 0.25 * extent);
  voxel_ = (extent + 2.0 * pad) / cells;
  box_center_ = 0.5 * (lo + hi);
  box_half_ = 0.5 * (hi - lo);
  origin_ = lo - Eigen::Vector3d::Constant(pad);
  const Eigen::Vector3d size = hi - lo + Eigen::Vector3d::Constant(2.0 * pad);
  nx_ = static_cast<int>(std::ceil(size.x() / voxel_)) + 1;
  ny_ = static_cast<int>(std::ceil(size.y() / voxel_)) + 1;
  nz_ = static_cast<int>(std::ceil(size.z() / voxel_)) + 1;
  grid_.assign(static_cast<std::size_t>(nx_) * ny_ * nz_, 0.0);

  // Unsigned distances from FCL; beyond `far` from the surface (farther than clearance
  // rows look), the previous voxel's value less a voxel, a lower bound (distance is
  // 1-Lipschitz), so a machine-sized mesh costs exact queries mostly near its surface.
  const double wall = 0.5 * std::sqrt(3.0) * voxel_;
  const double far = std::max(3.0 * voxel_ + wall, 0.25);
  for (int k = 0; k < nz_; ++k)
    for (int j = 0; j < ny_; ++j) {
      if (stop != nullptr && stop->load()) throw MeshReadStopped("the mesh's distance field was stopped by a signal");
      double previous = 0.0;
      for (int i = 0; i < nx_; ++i) {
        const double d = i > 0 && previous - voxel_ > far ? previous - voxel_
                                                          : mesh.pointDistance(origin_ + voxel_ * Eigen::Vector3d(i, j, k));
        grid_[(static_cast<std::size_t>(k) * ny_ + j) * nx_ + i] = d;
        previous = d;
      }
    }
  // Outside is what the border reaches without crossing the surface (voxels nearer to
  // the surface than half a voxel diagonal stop the fill); the rest far from it is inside.
  std::vector<char> outside(grid_.size(), 0);
  std::deque<std::size_t> queue;
  auto index = [&](int i, int j, int k) { return (static_cast<std::size_t>(k) * ny_ + j) * nx_ + i; };
  for (int k = 0; k < nz_; ++k)
    for (int j = 0; j < ny_; ++j)
      for (int i = 0; i < nx_; ++i)
        if (i == 0 || j == 0 || k == 0 || i == nx_ - 1 || j == ny_ - 1 || k == nz_ - 1) {
          outside[index(i, j, k)] = 1;
          queue.push_back(index(i, j, k));
        }
  while (!queue.empty()) {
    const std::size_t c = queue.front();
    queue.pop_front();
    const int i = static_cast<int>(c % nx_), j = static_cast<int>((c / nx_) % ny_), k = static_cast<int>(c / (nx_ * ny_));
    const int nb[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    for (const auto& o : nb) {
      const int a = i + o[0], b = j + o[1], e = k + o[2];
      if (a < 0 || b < 0 || e < 0 || a >= nx_ || b >= ny_ || e >= nz_) continue;
      const std::size_t n = index(a, b, e);
      if (outside[n] || grid_[n] < wall) continue;
      outside[n] = 1;
      queue.push_back(n);
    }
  }
  for (std::size_t c = 0; c < grid_.size(); ++c)
    if (!outside[c] && grid_[c] >= wall) grid_[c] = -grid_[c];
  // Trilinear interpolation of a 1-Lipschitz field errs by at most half a voxel
  // diagonal; segment sampling at half a voxel adds a quarter voxel.
  safety_ = wall + 0.25 * voxel_;
}

double SignedDistanceField::value(const Eigen::Vector3d& p, Eigen::Vector3d* gradient) const {
  if (!p.allFinite()) {  // a point at no place: treat it as deep inside, never index with it
    if (gradient) gradient->setZero();
    return kUnknown;
  }
  const Eigen::Vector3d g = (p - origin_) / voxel_;
  const Eigen::Vector3d top(nx_ - 1, ny_ - 1, nz_ - 1);
  const Eigen::Vector3d c = g.cwiseMax(0.0).cwiseMin(top);
  const int i = std::min(static_cast<int>(c.x()), nx_ - 2), j = std::min(static_cast<int>(c.y()), ny_ - 2),
            k = std::min(static_cast<int>(c.z()), nz_ - 2);
  const double fx = c.x() - i, fy = c.y() - j, fz = c.z() - k;
  double v[2][2][2];
  for (int a = 0; a < 2; ++a)
    for (int b = 0; b < 2; ++b)
      for (int e = 0; e < 2; ++e) v[a][b][e] = at(i + a, j + b, k + e);
  auto lerp = [](double x, double y, double t) { return x + t * (y - x); };
  const double x00 = lerp(v[0][0][0], v[1][0][0], fx), x10 = lerp(v[0][1][0], v[1][1][0], fx);
  const double x01 = lerp(v[0][0][1], v[1][0][1], fx), x11 = lerp(v[0][1][1], v[1][1][1], fx);
  const double y0 = lerp(x00, x10, fy), y1 = lerp(x01, x11, fy);
  double value = lerp(y0, y1, fz);
  Eigen::Vector3d grad;
  if (gradient) {
    const double dx = lerp(lerp(v[1][0][0] - v[0][0][0], v[1][1][0] - v[0][1][0], fy),
                           lerp(v[1][0][1] - v[0][0][1], v[1][1][1] - v[0][1][1], fy), fz);
    const double dy = lerp(x10 - x00, x11 - x01, fz);
    const double dz = y1 - y0;
    grad = Eigen::Vector3d(dx, dy, dz) / voxel_;
  }
  // Beyond the grid: the distance to the mesh's bounding box, a lower bound (the mesh
  // lies inside the box), at least the padding away.
  if ((g - c).squaredNorm() > 0.0) {
    value = pointBoxSigned(p - box_center_, box_half_, gradient ? &grad : nullptr);
  }
  if (gradient) *gradient = grad;
  return value;
}

SegmentDistance SignedDistanceField::segment(const Eigen::Vector3d& a, const Eigen::Vector3d& b) const {
  SegmentDistance out;
  if (!a.allFinite() || !b.allFinite()) {
    out.distance = kUnknown;
    return out;
  }
  // The part of the segment inside the grid, [t0, t1], by slabs: sampled at half a voxel
  // (at most the grid's diagonal, whatever the segment's length).
  const Eigen::Vector3d dir = b - a;
  const Eigen::Vector3d lo = origin_, hi = origin_ + voxel_ * Eigen::Vector3d(nx_ - 1, ny_ - 1, nz_ - 1);
  double t0 = 0.0, t1 = 1.0;
  for (int i = 0; i < 3 && t0 <= t1; ++i) {
    if (std::abs(dir[i]) < 1e-300) {
      if (a[i] < lo[i] || a[i] > hi[i]) t1 = -1.0;
      continue;
    }
    const double ta = (lo[i] - a[i]) / dir[i], tb = (hi[i] - a[i]) / dir[i];
    t0 = std::max(t0, std::min(ta, tb));
    t1 = std::min(t1, std::max(ta, tb));
  }
  double best = std::numeric_limits<double>::infinity(), best_u = 0.0;
  Eigen::Vector3d best_g = Eigen::Vector3d::Zero();
  if (t0 <= t1) {
    const int n = std::max(1, static_cast<int>(std::ceil((t1 - t0) * dir.norm() / (0.5 * voxel_))));
    for (int k = 0; k <= n; ++k) {
      const double u = t0 + (t1 - t0) * k / n;
      const double v = value(a + u * dir);
      if (v < best) best = v, best_u = u;
    }
    best = value(a + best_u * dir, &best_g);
  }
  // Beyond the grid the field is the distance to the mesh's bounding box: in closed form
  // on the parts outside. Its closest-point parameter s on a part [p, q] is recovered
  // from the gradient split (1 - s) n, s n.
  auto outside = [&](double ua, double ub) {
    if (!(ub > ua)) return;
    const SegmentDistance d = segmentBox(a + ua * dir, a + ub * dir, box_center_, Eigen::Matrix3d::Identity(), box_half_);
    if (!(d.distance < best)) return;
    const double na = d.d_a.norm(), nb = d.d_b.norm();
    best = d.distance;
    best_u = ua + (na + nb > 0.0 ? nb / (na + nb) : 0.0) * (ub - ua);
    best_g = d.d_a + d.d_b;
  };
  if (t0 > t1) {
    outside(0.0, 1.0);
  } else {
    outside(0.0, t0);
    outside(t1, 1.0);
  }
  out.distance = best - safety_;
  out.d_a = (1.0 - best_u) * best_g;
  out.d_b = best_u * best_g;
  return out;
}

}  // namespace modsynth::geometry
