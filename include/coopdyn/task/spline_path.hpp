#pragma once
/// @file spline_path.hpp
/// @brief M's path through waypoints, parameterised by arc length s in
/// [0, L] (docs/path_motion.md): position, tangent angle theta(s),
/// curvature kappa(s) = dtheta/ds and its first two s-derivatives.
///
/// The curve is the quintic interpolating spline through the waypoints
/// (quintic_spline.hpp, Eigen's Splines module) in the chord-length
/// parameter p (the cumulative distance between waypoints, m), so it is C4
/// in p; |dc/dp| does not vanish (a cusp is refused), so it is C4 in s too.
///
/// Arc length: s(p) = int |dc/dp| dp is tabulated at knots with p, dp/ds
/// and d^2p/ds^2 there (every spline knot, and each span halved until one
/// 6-point Gauss-Legendre pass agrees with two over its halves to
/// 16 eps (1 + L), the tangent turns by at most 0.5 rad between knots, and
/// the quintic Hermite interpolant of p(s) between two knots is within
/// kArcLengthTolerance L / 4 of p at a quarter, half and three quarters of
/// the interval). p(s) is that Hermite interpolant, C2 across knots. The
/// derivatives with respect to s are exact at p (chain rule through
/// dp/ds = 1/|dc/dp|): the tangent is a unit vector to rounding whatever the
/// table's error. That error (the arc length of the curve up to the point
/// evaluate(s) returns, less s) is below kArcLengthTolerance relative to L
/// (tests/task/test_spline_path.cpp measures it). Outside [0, L], p(s) is
/// Newton's method on s(p) from the end knot.
///
/// Construction allocates and throws; evaluate() neither allocates nor
/// throws. Outside [0, L] the end spans' polynomials continue.

#include <Eigen/Core>
#include <cmath>
#include <cstddef>
#include <limits>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "coopdyn/core/errors.hpp"
#include "coopdyn/task/knot_search.hpp"
#include "coopdyn/task/path.hpp"
#include "coopdyn/task/quintic_spline.hpp"

namespace coopdyn {

/// M's path at arc length s.
template <typename Scalar>
struct PathPointT {
  Scalar s;         ///< arc length (m)
  Scalar x;         ///< x_M (m)
  Scalar y;         ///< y_M (m)
  Scalar theta;     ///< tangent angle (rad), continuous along the path (not wrapped)
  Scalar kappa;     ///< curvature dtheta/ds (1/m), positive turning left
  Scalar kappa_s;   ///< dkappa/ds (1/m^2)
  Scalar kappa_ss;  ///< d^2 kappa/ds^2 (1/m^3)
};

/// A waypoint list that does not make a path; index() is the waypoint's
/// (0-based), so that a reader can name its row.
class WaypointError : public TrajectoryError {
 public:
  /// index: the waypoint's row (0-based); problem: what is wrong with it.
  WaypointError(long index, const std::string& problem)
      : TrajectoryError("waypoint " + std::to_string(index + 1) + ": " + problem), index_(index) {}
  /// The offending waypoint (0-based); -1 for the list as a whole.
  long index() const noexcept { return index_; }

 private:
  long index_;
};

/// M's path: the C4 quintic spline through waypoints, by arc length.
template <typename Scalar>
class SplinePathT {
 public:
  using Waypoints = Eigen::Matrix<Scalar, 2, Eigen::Dynamic>;
  using Vector2 = Eigen::Matrix<Scalar, 2, 1>;
  /// Bound on the arc-length error |arc length up to evaluate(s) - s| / L
  /// (measured: tests/task/test_spline_path.cpp).
  static constexpr double kArcLengthTolerance = 1e-12;
  /// The least |dc/dp| (dimensionless: p is the chord length) before the
  /// path counts as having a cusp.
  static constexpr double kCuspSpeed = 1e-6;

  /// Fits the path through the waypoints (2 x n, m): at least two, all
  /// finite, no two consecutive ones equal. Throws WaypointError naming the
  /// waypoint, or for a cusp (the spline's tangent vanishes) the interval.
  explicit SplinePathT(const Waypoints& waypoints) {
    const Eigen::Index n = waypoints.cols();
    if (n < 2) throw WaypointError(-1, "a path needs at least two waypoints, got " + std::to_string(n));
    Eigen::Matrix<Scalar, 1, Eigen::Dynamic> chord(n);
    for (Eigen::Index k = 0; k < n; ++k) {
      if (!waypoints.col(k).allFinite()) throw WaypointError(k, "is not finite");
      if (k == 0) {
        chord(0) = Scalar(0);
        continue;
      }
      const Scalar d = (waypoints.col(k) - waypoints.col(k - 1)).norm();
      if (!(d > Scalar(0))) throw WaypointError(k, "repeats waypoint " + std::to_string(k));
      chord(k) = chord(k - 1) + d;
      if (!(chord(k) > chord(k - 1))) throw WaypointError(k, "is too close to waypoint " + std::to_string(k));
    }
    if (n > QuinticSplineT<Scalar, 2>::kMaxPoints) {
      throw WaypointError(-1, std::to_string(n) + " waypoints, more than " +
                                  std::to_string(QuinticSplineT<Scalar, 2>::kMaxPoints));
    }
    curve_ = QuinticSplineT<Scalar, 2>(chord, waypoints);
    chord_.assign(chord.data(), chord.data() + n);
    tabulate();
    guide_ = KnotGuide<Scalar>(s_, s_.size());
    inverseWidth_.resize(s_.size());
    for (std::size_t k = 0; k + 1 < s_.size(); ++k) inverseWidth_[k] = Scalar(1) / (s_[k + 1] - s_[k]);
    span_.resize(p_.size());
    for (std::size_t k = 0; k < p_.size(); ++k) span_[k] = curve_.span(p_[k]);
    waypointS_.resize(static_cast<std::size_t>(n));
    for (Eigen::Index k = 0; k < n; ++k) waypointS_[static_cast<std::size_t>(k)] = arcLengthAt(chord(k));
  }

  /// The path's length L (m).
  Scalar length() const noexcept { return s_.back(); }

  /// Position, tangent angle, curvature and its first two s-derivatives at arc length s (m).
  PathPointT<Scalar> evaluate(const Scalar& s) const noexcept {
    std::size_t k = 0;
    const Scalar p = parameterAt(s, &k);
    return pointAt(p, s, k);
  }

  /// (x_M, y_M) at arc length s (m).
  Vector2 position(const Scalar& s) const noexcept { return curve_(parameterAt(s)); }

  /// The chord-length parameter p (m) of the point at arc length s.
  Scalar parameterAt(const Scalar& s) const noexcept {
    std::size_t k = 0;
    return parameterAt(s, &k);
  }

  /// The arc length (m) of the point at chord-length parameter p, from the table.
  Scalar arcLengthAt(const Scalar& p) const noexcept {
    const std::size_t k = lastKnotAtOrBelow(p_, p_.size(), p);
    return s_[k] + integrateSpeed(p_[k], p);
  }

  /// The arc length (m) of the point of the path nearest `point` near the
  /// arc length `guess` (Newton's method on (c(s) - point) . e(theta(s)) = 0).
  Scalar project(const Vector2& point, const Scalar& guess) const noexcept {
    using std::abs;
    using std::cos;
    using std::sin;
    Scalar s = guess;
    for (int it = 0; it < 20; ++it) {
      const PathPointT<Scalar> pt = evaluate(s);
      const Vector2 d(pt.x - point(0), pt.y - point(1));
      const Vector2 t(cos(pt.theta), sin(pt.theta)), n(-sin(pt.theta), cos(pt.theta));
      const Scalar step = d.dot(t) / (Scalar(1) + pt.kappa * d.dot(n));
      s -= step;
      if (!(abs(step) > Scalar(4 * eps()) * (abs(s) + length()))) break;
    }
    return s;
  }

  /// Number of waypoints.
  std::size_t waypointCount() const noexcept { return waypointS_.size(); }
  /// The arc length (m) at waypoint k: 0 at the first, L at the last.
  Scalar waypointArcLength(std::size_t k) const noexcept { return waypointS_[k]; }
  /// The arc lengths (m) of the spline's knots, 0 to L: the points where
  /// the path's fifth derivative may jump, breakpoints for a quadrature.
  const std::vector<Scalar>& knotArcLengths() const noexcept { return knotS_; }
  /// The spline in the chord-length parameter.
  const QuinticSplineT<Scalar, 2>& curve() const noexcept { return curve_; }
  /// The number of knots of the arc-length table.
  std::size_t tableSize() const noexcept { return p_.size(); }

 private:
  static double eps() { return static_cast<double>(std::numeric_limits<Scalar>::epsilon()); }

  Scalar speed(const Scalar& p) const noexcept { return curve_.firstDerivative(p).norm(); }

  Scalar integrateSpeed(const Scalar& a, const Scalar& b) const noexcept {
    const auto f = [this](const Scalar& p) { return Eigen::Matrix<Scalar, 1, 1>(speed(p)); };
    return gaussLegendre<1>(f, a, b, Scalar(1e300))(0);
  }

  // p(s): the quintic Hermite interpolant between the table's knots
  // (Newton's method outside [0, L]); k is the knot below s.
  Scalar parameterAt(const Scalar& s, std::size_t* k) const noexcept {
    using std::abs;
    *k = guide_.lastAtOrBelow(s_, s);
    if (s >= s_.front() && *k + 1 < s_.size()) return hermite(*k, (s - s_[*k]) * inverseWidth_[*k]);
    const Scalar pk = p_[*k], sk = s_[*k];
    Scalar p = pk + (s - sk) / speed(pk);
    const Scalar tol = Scalar(4 * eps()) * (abs(p) + p_.back());
    for (int it = 0; it < 16; ++it) {
      const Scalar step = (sk + integrateSpeed(pk, p) - s) / speed(p);
      p -= step;
      if (!(abs(step) > tol)) break;
    }
    return p;
  }

  // The quintic Hermite interpolant of p(s) on [s_k, s_k+1] from p, dp/ds, d^2p/ds^2 at both ends,
  // at t = (s - s_k) / (s_k+1 - s_k).
  Scalar hermite(std::size_t k, const Scalar& t) const noexcept {
    const Scalar h = s_[k + 1] - s_[k];
    const Scalar t2 = t * t, t3 = t2 * t, t4 = t3 * t, t5 = t4 * t;
    const Scalar H0 = Scalar(1) - Scalar(10) * t3 + Scalar(15) * t4 - Scalar(6) * t5;
    const Scalar H1 = t - Scalar(6) * t3 + Scalar(8) * t4 - Scalar(3) * t5;
    const Scalar H2 = (t2 - Scalar(3) * t3 + Scalar(3) * t4 - t5) / Scalar(2);
    const Scalar H3 = (t3 - Scalar(2) * t4 + t5) / Scalar(2);
    const Scalar H4 = -Scalar(4) * t3 + Scalar(7) * t4 - Scalar(3) * t5;
    const Scalar H5 = Scalar(10) * t3 - Scalar(15) * t4 + Scalar(6) * t5;
    return p_[k] * H0 + h * d1_[k] * H1 + h * h * d2_[k] * H2 + p_[k + 1] * H5 + h * d1_[k + 1] * H4 +
           h * h * d2_[k + 1] * H3;
  }

  // dp/ds and d^2p/ds^2 at p: 1/sigma and -sigma_p / sigma^3.
  std::pair<Scalar, Scalar> parameterRates(const Scalar& p) const {
    const SplineDerivativesT<Scalar, 2> d = curve_.evaluate(p);
    const Scalar sigma = d.col(1).norm();
    const Scalar sigma_p = d.col(1).dot(d.col(2)) / sigma;
    return {Scalar(1) / sigma, -sigma_p / (sigma * sigma * sigma)};
  }

  PathPointT<Scalar> pointAt(const Scalar& p, const Scalar& s, std::size_t k) const noexcept {
    using std::abs;
    using std::atan2;
    using std::sqrt;
    // The table's interval lies in one span (every spline knot is a table knot), so it names the span;
    // p is within rounding of the interval.
    const SplineDerivativesT<Scalar, 2> d = curve_.evaluate(p, span_[k]);
    const auto cross = [](const Vector2& a, const Vector2& b) { return a(0) * b(1) - a(1) * b(0); };
    const Vector2 c1 = d.col(1), c2 = d.col(2), c3 = d.col(3), c4 = d.col(4);
    const Scalar sq = c1.squaredNorm(), sigma = sqrt(sq);
    const Scalar X2 = cross(c1, c2), X3 = cross(c1, c3), X3p = cross(c2, c3) + cross(c1, c4);
    const Scalar D2 = c1.dot(c2), D2p = c2.squaredNorm() + c1.dot(c3);
    // One division: the powers of 1/sigma (the same to rounding as dividing by each power).
    const Scalar r1 = Scalar(1) / sigma, r2 = r1 * r1, r3 = r2 * r1, r4 = r2 * r2, r5 = r3 * r2;
    const Scalar sigma_p = D2 * r1;
    // kappa = X2 / sigma^3 and its p-derivatives; then d/ds = (1/sigma) d/dp.
    const Scalar kappa = X2 * r3;
    const Scalar kappa_p = X3 * r3 - Scalar(3) * X2 * D2 * r5;
    const Scalar kappa_pp =
        X3p * r3 - Scalar(3) * X3 * sigma_p * r4 -
        Scalar(3) * ((X3 * D2 + X2 * D2p) * r5 - Scalar(5) * X2 * D2 * sigma_p * (r5 * r1));
    PathPointT<Scalar> out;
    out.s = s;
    out.x = d(0, 0);
    out.y = d(1, 0);
    // theta on the knot's branch: theta_k plus the turn from the knot's unit tangent e_k, in
    // practice at most 0.5 rad (the tangent turns by at most that between knots), so that
    // tan(turn / 2) = across / (sigma + along) is at most tan(0.25) and the arctangent's series
    // is short; atan2 for a larger turn.
    const Vector2& e = tangent_[k];
    const Scalar along = e.dot(c1), across = cross(e, c1);
    const Scalar half = across / (sigma + along);
    const Scalar turn =
        abs(half) <= Scalar(kSmallTangent) ? Scalar(2) * smallArctangent(half) : atan2(across, along);
    out.theta = theta_[k] + turn;
    out.kappa = kappa;
    out.kappa_s = kappa_p * r1;
    out.kappa_ss = kappa_pp * r2 - kappa_p * sigma_p * r3;
    return out;
  }

  // The bound on |z| below which smallArctangent is exact: tan(0.25), rounded up.
  static constexpr double kSmallTangent = 0.2554;

  // atan(z) for |z| <= kSmallTangent: its alternating series to z^29, whose remainder (below
  // the next term, 0.2554^31 / 31 = 1.3e-20) is far below the rounding of the result. The
  // series in z^4, the even and the odd terms apart: two chains of 8 and 7 steps, not one of 15.
  static Scalar smallArctangent(const Scalar& z) noexcept {
    const Scalar z2 = z * z, z4 = z2 * z2;
    Scalar even(0), odd(0);  // sum of z^(4j) / (4j + 1) and of -z^(4j) / (4j + 3)
    for (int j = 7; j >= 0; --j) {
      even = Scalar(1.0 / (4 * j + 1)) + z4 * even;
      if (j < 7) odd = Scalar(-1.0 / (4 * j + 3)) + z4 * odd;
    }
    return z * (even + z2 * odd);
  }

  // The arc-length table over every span of the spline.
  void tabulate() {
    const std::vector<Scalar> knots = curve_.knots();
    p_.assign(1, knots.front());
    s_.assign(1, Scalar(0));
    const std::pair<Scalar, Scalar> r0 = parameterRates(knots.front());
    d1_.assign(1, r0.first);
    d2_.assign(1, r0.second);
    theta_.assign(1, tangentAngle(knots.front(), Scalar(0)));
    knotS_.assign(1, Scalar(0));
    tangent_.assign(1, unitTangent(knots.front()));
    // An estimate of L for the tolerance: the chord length is a lower bound.
    const Scalar total = knots.back() - knots.front();
    for (std::size_t j = 0; j + 1 < knots.size(); ++j) {
      refine(knots[j], knots[j + 1], total, 0);
      knotS_.push_back(s_.back());
    }
  }

  void refine(const Scalar& a, const Scalar& b, const Scalar& total, int depth) {
    using std::abs;
    const Scalar m = (a + b) / Scalar(2);
    for (const Scalar& p : {a, m, b}) {
      if (!(speed(p) > Scalar(kCuspSpeed))) cusp(p);
    }
    const Scalar whole = integrateSpeed(a, b), left = integrateSpeed(a, m), right = integrateSpeed(m, b);
    const Scalar theta_b = tangentAngle(b, theta_.back());
    const bool accurate = abs(whole - left - right) <= Scalar(16 * eps()) * (Scalar(1) + total);
    const bool gentle = abs(theta_b - theta_.back()) <= Scalar(0.5);
    // The Hermite interpolant of p(s) over [a, b] against p at three inner points.
    const std::pair<Scalar, Scalar> rb = parameterRates(b);
    p_.push_back(b);
    s_.push_back(s_.back() + left + right);
    d1_.push_back(rb.first);
    d2_.push_back(rb.second);
    bool smooth = true;
    const std::size_t k = p_.size() - 2;
    for (const double f : {0.25, 0.5, 0.75}) {
      const Scalar pf = a + (b - a) * Scalar(f);
      const Scalar sf = s_[k] + integrateSpeed(a, pf);
      if (abs(hermite(k, (sf - s_[k]) / (s_[k + 1] - s_[k])) - pf) > Scalar(kArcLengthTolerance / 4) * total)
        smooth = false;
    }
    p_.pop_back();
    s_.pop_back();
    d1_.pop_back();
    d2_.pop_back();
    if (p_.size() > (std::size_t(1) << 20)) {
      throw TrajectoryError(
          "path: the arc-length table needs more than 2^20 knots (a path too long or "
          "too tightly curved)");
    }
    if (depth < 40 && !(accurate && gentle && smooth)) {
      refine(a, m, total, depth + 1);
      refine(m, b, total, depth + 1);
      return;
    }
    p_.push_back(b);
    s_.push_back(s_.back() + left + right);
    d1_.push_back(rb.first);
    d2_.push_back(rb.second);
    theta_.push_back(theta_b);
    tangent_.push_back(unitTangent(b));
  }

  Vector2 unitTangent(const Scalar& p) const { return curve_.firstDerivative(p).normalized(); }

  // The tangent angle at p on the branch nearest `near` (rad).
  Scalar tangentAngle(const Scalar& p, const Scalar& near) const {
    const Vector2 t = curve_.firstDerivative(p);
    return near + std::remainder(std::atan2(t(1), t(0)) - near, Scalar(2 * EIGEN_PI));
  }

  [[noreturn]] void cusp(const Scalar& p) const {
    std::size_t k = 0;
    while (k + 2 < chord_.size() && chord_[k + 1] <= p) ++k;
    std::ostringstream os;
    os.precision(6);
    os << "path: the spline through the waypoints has a cusp (its tangent vanishes) between waypoints "
       << k + 1 << " and " << k + 2 << ", about " << static_cast<double>(p) << " m along the waypoints";
    throw TrajectoryError(os.str());
  }

  QuinticSplineT<Scalar, 2> curve_;
  std::vector<Scalar> chord_;         // waypoints' chord parameters
  std::vector<Scalar> p_, s_;         // the arc-length table: parameter and arc length at each knot
  KnotGuide<Scalar> guide_;           // the table's knot below s, in O(1)
  std::vector<Scalar> inverseWidth_;  // 1 / (s_k+1 - s_k)
  std::vector<Scalar> d1_, d2_;       // dp/ds and d^2p/ds^2 at each knot
  std::vector<Scalar> theta_;         // unwrapped tangent angle at each knot
  std::vector<Vector2> tangent_;      // the unit tangent at each knot
  std::vector<std::size_t> span_;     // the spline's span of each knot's interval
  std::vector<Scalar> knotS_;         // arc length at the spline's knots
  std::vector<Scalar> waypointS_;     // arc length at each waypoint
};

using PathPoint = PathPointT<double>;
using SplinePath = SplinePathT<double>;

}  // namespace coopdyn
