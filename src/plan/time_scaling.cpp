#include "modsynth/plan/time_scaling.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace modsynth::plan {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Grid intervals per piece: at least this many, at most the second.
constexpr int kMinIntervals = 4;
constexpr int kMaxIntervals = 5000;

// lo <= alpha u + beta x <= hi, scaled so that max(|alpha|, |beta|) = 1 (or both 0).
struct Bound {
  double alpha, beta, lo, hi;
};

void addBound(std::vector<Bound>& out, double alpha, double beta, double lo, double hi) {
  const double s = std::max(std::abs(alpha), std::abs(beta));
  if (s > 0.0) out.push_back({alpha / s, beta / s, lo / s, hi / s});
  else out.push_back({0.0, 0.0, lo, hi});
}

constexpr double kTiny = 1e-12;

// The interval of x in [0, cap] for which some u meets every bound (Fourier-Motzkin:
// every lower bound on u below every upper bound). False when it is empty.
bool feasibleX(const std::vector<Bound>& bounds, double cap, double* x_lo, double* x_hi) {
  double lo = 0.0, hi = cap;
  struct Line {
    double p, r;  // u >= p + r x (lower) or u <= p + r x (upper)
  };
  std::vector<Line> lower, upper;
  auto keep = [&](double c, double rhs) {  // c x <= rhs
    if (c > kTiny) hi = std::min(hi, rhs / c);
    else if (c < -kTiny) lo = std::max(lo, rhs / c);
    else if (rhs < -1e-9) hi = -kInf;
  };
  for (const Bound& b : bounds) {
    if (std::abs(b.alpha) <= kTiny) {
      keep(b.beta, b.hi);
      keep(-b.beta, -b.lo);
      continue;
    }
    const double r = -b.beta / b.alpha;
    const Line from_lo{b.lo / b.alpha, r}, from_hi{b.hi / b.alpha, r};
    lower.push_back(b.alpha > 0.0 ? from_lo : from_hi);
    upper.push_back(b.alpha > 0.0 ? from_hi : from_lo);
  }
  for (const Line& l : lower)
    for (const Line& u : upper) keep(l.r - u.r, u.p - l.p);
  *x_lo = lo;
  *x_hi = hi;
  return hi >= lo - 1e-12 * std::max(1.0, std::abs(lo));
}

// The largest u that meets every bound at x (the smallest upper bound, raised to the
// largest lower bound where rounding crosses them).
double largestU(const std::vector<Bound>& bounds, double x) {
  double lo = -kInf, hi = kInf;
  for (const Bound& b : bounds) {
    if (std::abs(b.alpha) <= kTiny) continue;
    const double a = (b.lo - b.beta * x) / b.alpha, c = (b.hi - b.beta * x) / b.alpha;
    lo = std::max(lo, std::min(a, c));
    hi = std::min(hi, std::max(a, c));
  }
  return hi >= lo ? hi : lo;
}

struct PieceTiming {
  std::vector<double> s, x, u;  // grid points; u per interval
  bool ok = false;
};

// One straight piece a -> a + delta, time-optimally; ok false when some grid point has
// no feasible timing.
PieceTiming timePiece(const Eigen::VectorXd& a, const Eigen::VectorXd& delta, const JointLimits& limits,
                      const TorqueModel& torque) {
  const int n = static_cast<int>(a.size());
  const int N = std::clamp(static_cast<int>(std::ceil(delta.cwiseAbs().maxCoeff() / kGridStep)), kMinIntervals,
                           kMaxIntervals);
  const double ds = 1.0 / N;
  PieceTiming out;
  out.s.resize(N + 1);
  for (int i = 0; i <= N; ++i) out.s[i] = static_cast<double>(i) / N;

  // Per grid point: the speed cap on x and the torque terms tau = A u + B x + C.
  std::vector<double> cap(N + 1, kInf);
  for (int j = 0; j < n; ++j)
    if (delta[j] != 0.0) {
      const double v = kLimitMargin * limits.speed[j] / std::abs(delta[j]);
      for (double& c : cap) c = std::min(c, v * v);
    }
  const bool with_torque = torque && limits.torque.size() == n && (limits.torque.array() > 0.0).any();
  std::vector<Eigen::VectorXd> A, B, C;
  if (with_torque) {
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
    for (int i = 0; i <= N; ++i) {
      const Eigen::VectorXd q = a + out.s[i] * delta;
      C.push_back(torque(q, zero, zero));
      A.push_back(torque(q, zero, delta) - C.back());
      B.push_back(torque(q, delta, zero) - C.back());
    }
  }
  // The bounds on (u, x_i) of interval i: the limits at point i with (u, x_i) and at
  // point i + 1 with (u, x_i + 2 ds u).
  auto intervalBounds = [&](int i) {
    std::vector<Bound> bounds;
    for (int j = 0; j < n; ++j)
      if (delta[j] != 0.0) {
        const double acc = kLimitMargin * limits.acceleration[j];
        addBound(bounds, delta[j], 0.0, -acc, acc);
      }
    if (with_torque)
      for (int j = 0; j < n; ++j) {
        if (!(limits.torque[j] > 0.0)) continue;
        const double T = kTorqueMargin * limits.torque[j];
        addBound(bounds, A[i][j], B[i][j], -T - C[i][j], T - C[i][j]);
        addBound(bounds, A[i + 1][j] + 2.0 * ds * B[i + 1][j], B[i + 1][j], -T - C[i + 1][j], T - C[i + 1][j]);
      }
    return bounds;
  };
  // The arm stands still at both ends: it must hold itself there.
  if (with_torque)
    for (const int i : {0, N})
      for (int j = 0; j < n; ++j)
        if (limits.torque[j] > 0.0 && std::abs(C[i][j]) > kTorqueMargin * limits.torque[j]) return out;
  // Backward: K_i, the x at point i from which the end is reachable at rest.
  std::vector<double> k_lo(N + 1, 0.0), k_hi(N + 1, 0.0);
  std::vector<std::vector<Bound>> bounds(N);
  for (int i = N - 1; i >= 0; --i) {
    bounds[i] = intervalBounds(i);
    addBound(bounds[i], 2.0 * ds, 1.0, k_lo[i + 1], k_hi[i + 1]);
    if (!feasibleX(bounds[i], cap[i], &k_lo[i], &k_hi[i])) return out;
    // A point inside the piece that only x = 0 passes would take forever.
    if (i > 0 && !(k_hi[i] > 0.0)) return out;
  }
  if (k_lo[0] > 1e-9) return out;
  // Forward: the largest acceleration that stays controllable.
  out.x.assign(N + 1, 0.0);
  out.u.assign(N, 0.0);
  for (int i = 0; i < N; ++i) {
    double next = out.x[i] + 2.0 * ds * largestU(bounds[i], out.x[i]);
    next = std::clamp(next, std::max(0.0, k_lo[i + 1]), std::max(0.0, k_hi[i + 1]));
    if (i + 1 == N) next = 0.0;
    out.x[i + 1] = next;
    out.u[i] = (next - out.x[i]) / (2.0 * ds);
    if (!std::isfinite(out.u[i])) return out;  // a torque model that gave no number
  }
  out.ok = true;
  return out;
}

}  // namespace

JointLimits jointLimits(const model::Chain& chain, bool peak) {
  const int n = chain.numJoints();
  JointLimits out{Eigen::VectorXd(n), Eigen::VectorXd(n), Eigen::VectorXd(n)};
  for (int j = 0; j < n; ++j) {
    const model::JointInfo& info = chain.joints[j];
    out.speed[j] = info.max_speed > 0.0 ? info.max_speed : model::kDefaultMaxSpeed;
    out.acceleration[j] = info.max_acceleration > 0.0 ? info.max_acceleration : model::kDefaultMaxAcceleration;
    out.torque[j] = peak && info.peak_torque > 0.0 ? info.peak_torque : info.continuous_torque;
  }
  return out;
}

MotionTooLong::MotionTooLong(double rows_needed, double seconds_needed, int max_rows)
    : std::length_error("the motion would need " + std::to_string(static_cast<long long>(std::min(rows_needed, 9e18))) +
                        " rows (at most " + std::to_string(max_rows) + ")"),
      rows(rows_needed), seconds(seconds_needed) {}

TimedPath timePath(const std::vector<Eigen::VectorXd>& vertices, const JointLimits& limits, const TorqueModel& torque,
                   double max_row_interval, int max_rows) {
  if (!(max_row_interval > 0.0)) throw std::invalid_argument("timePath: row interval must be > 0");
  const auto start = std::chrono::steady_clock::now();
  TimedPath out;
  out.vertex_row.assign(vertices.size(), -1);
  if (vertices.empty()) return out;
  const int n = static_cast<int>(vertices.front().size());
  auto addRow = [&](double t, const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd) {
    out.t.push_back(t);
    out.q.push_back(q);
    out.qd.push_back(qd);
    out.qdd.push_back(qdd);
  };
  // Every piece timed first, and the rows counted before one is made: a slow joint
  // could otherwise ask for more rows than memory holds.
  std::vector<PieceTiming> pieces(vertices.size());
  auto interval = [](const PieceTiming& piece, int i) {
    return 2.0 * (piece.s[i + 1] - piece.s[i]) / (std::sqrt(piece.x[i]) + std::sqrt(piece.x[i + 1]));
  };
  double rows = 1.0, duration = 0.0;
  for (std::size_t k = 1; k < vertices.size(); ++k) {
    const Eigen::VectorXd delta = vertices[k] - vertices[k - 1];
    if (!(delta.cwiseAbs().maxCoeff() > kSameVertex)) continue;  // a repeated vertex: the same row
    PieceTiming& piece = pieces[k];
    piece = timePiece(vertices[k - 1], delta, limits, torque);
    if (!piece.ok) {
      out.torque_infeasible.push_back(static_cast<int>(k) - 1);
      piece = timePiece(vertices[k - 1], delta, limits, nullptr);
      if (!piece.ok) throw std::logic_error("timePath: a piece without torque limits has no timing");
    }
    for (int i = 0; i + 1 < static_cast<int>(piece.s.size()); ++i) {
      const double dt = interval(piece, i);
      duration += dt;
      rows += std::max(1.0, std::ceil(dt / max_row_interval));
    }
  }
  if (!(rows <= static_cast<double>(max_rows))) throw MotionTooLong(rows, duration, max_rows);

  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
  addRow(0.0, vertices.front(), zero, zero);
  out.vertex_row[0] = 0;
  double t0 = 0.0;
  for (std::size_t k = 1; k < vertices.size(); ++k) {
    const Eigen::VectorXd& a = vertices[k - 1];
    const Eigen::VectorXd delta = vertices[k] - a;
    const PieceTiming& piece = pieces[k];
    if (piece.u.empty()) {  // a repeated vertex: the same row
      out.vertex_row[k] = static_cast<int>(out.t.size()) - 1;
      continue;
    }
    // The vertex's row accelerates into this piece.
    out.qdd.back() = piece.u[0] * delta;
    double t = t0;
    const int N = static_cast<int>(piece.u.size());
    for (int i = 0; i < N; ++i) {
      const double v0 = std::sqrt(piece.x[i]), v1 = std::sqrt(piece.x[i + 1]), u = piece.u[i];
      const double dt = interval(piece, i);
      const int sub = std::max(1, static_cast<int>(std::ceil(dt / max_row_interval)));
      for (int m = 1; m < sub; ++m) {
        const double tau = dt * m / sub;
        const double s = piece.s[i] + v0 * tau + 0.5 * u * tau * tau;
        addRow(t + tau, a + s * delta, (v0 + u * tau) * delta, u * delta);
      }
      t += dt;
      if (i + 1 == N) addRow(t, vertices[k], zero, zero);
      else addRow(t, a + piece.s[i + 1] * delta, v1 * delta, piece.u[i + 1] * delta);
    }
    t0 = t;
    out.vertex_row[k] = static_cast<int>(out.t.size()) - 1;
  }
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

}  // namespace modsynth::plan
