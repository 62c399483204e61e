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
/// 16 eps (1 + L), the tangent turns by at most 0.25 rad between knots, and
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
#include <array>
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
    intervals_.resize(s_.size());
    for (std::size_t k = 0; k < s_.size(); ++k) {
      // The last entry serves s beyond L: its reference direction is the end knot's.
      Interval& in = intervals_[k];
      in.s = s_[k];
      in.span = curve_.span(p_[k]);
      Scalar pReference = p_[k];
      if (k + 1 < s_.size()) {
        in.inverseWidth = Scalar(1) / (s_[k + 1] - s_[k]);
        in.hermite = hermiteCoefficients(k);
        pReference = polynomial(in.hermite, Scalar(0.5));
      }
      in.theta = tangentAngle(pReference, theta_[k]);
      const Vector2 e = unitTangent(pReference);
      in.ex = e(0);
      in.ey = e(1);
    }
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
    if (s >= s_.front() && *k + 1 < s_.size()) {
      const Interval& in = intervals_[*k];
      return polynomial(in.hermite, (s - in.s) * in.inverseWidth);
    }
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
    return polynomial(hermiteCoefficients(k), t);
  }

  // That interpolant's coefficients in t, a_0 .. a_5: the Hermite basis expanded, with the
  // difference p_k+1 - p_k (not p_k+1 itself) so that no large term cancels.
  using HermiteCoefficients = std::array<Scalar, 6>;
  HermiteCoefficients hermiteCoefficients(std::size_t k) const noexcept {
    const Scalar h = s_[k + 1] - s_[k];
    const Scalar dp = p_[k + 1] - p_[k], v0 = h * d1_[k], v1 = h * d1_[k + 1];
    const Scalar a0 = h * h * d2_[k], a1 = h * h * d2_[k + 1];
    return {p_[k],
            v0,
            a0 / Scalar(2),
            Scalar(10) * dp - Scalar(6) * v0 - Scalar(4) * v1 - Scalar(1.5) * a0 + a1 / Scalar(2),
            Scalar(-15) * dp + Scalar(8) * v0 + Scalar(7) * v1 + Scalar(1.5) * a0 - a1,
            Scalar(6) * dp - Scalar(3) * v0 - Scalar(3) * v1 - a0 / Scalar(2) + a1 / Scalar(2)};
  }

  // a_0 + a_1 t + ... + a_5 t^5 in Estrin's scheme (a chain of three multiply-adds, not five:
  // evaluate() waits on this value).
  static Scalar polynomial(const HermiteCoefficients& a, const Scalar& t) noexcept {
    const Scalar t2 = t * t;
    return (a[0] + t * a[1]) + t2 * ((a[2] + t * a[3]) + t2 * (a[4] + t * a[5]));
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
    const Interval& in = intervals_[k];
    Scalar cx[5], cy[5];  // x_M and y_M and their first four p-derivatives
    curve_.evaluateComponent(p, in.span, 0, cx);
    curve_.evaluateComponent(p, in.span, 1, cy);
    const Scalar x1 = cx[1], y1 = cy[1], x2 = cx[2], y2 = cy[2], x3 = cx[3], y3 = cy[3];
    const Scalar x4 = cx[4], y4 = cy[4];
    // With c_m the m-th p-derivative of the curve: sigma = |c_1|, X2 = c_1 x c_2, X3 = c_1 x c_3
    // and its p-derivative X3p, D2 = c_1 . c_2 and its p-derivative D2p.
    const Scalar sq = x1 * x1 + y1 * y1, r2 = Scalar(1) / sq, sigma = sqrt(sq);
    const Scalar X2 = x1 * y2 - y1 * x2, X3 = x1 * y3 - y1 * x3;
    const Scalar X3p = (x2 * y3 - y2 * x3) + (x1 * y4 - y1 * x4);
    const Scalar D2 = x1 * x2 + y1 * y2, D2p = (x2 * x2 + y2 * y2) + (x1 * x3 + y1 * y3);
    // The powers ri = sigma^-i from one division and the square root.
    const Scalar r1 = sigma * r2, r3 = r2 * r1, r4 = r2 * r2, r5 = r4 * r1;
    // kappa = X2 / sigma^3 and d/ds = (1/sigma) d/dp, with g = sigma_p / sigma = D2 / sigma^2:
    // kappa_s = (X3 - 3 X2 g) / sigma^4,
    // kappa_ss = (X3p - 7 X3 g + X2 (18 g^2 - 3 D2p / sigma^2)) / sigma^5.
    const Scalar g = D2 * r2;
    PathPointT<Scalar> out;
    out.s = s;
    out.x = cx[0];
    out.y = cy[0];
    // theta: the interval's reference angle (the tangent's at its middle) plus the turn from that
    // direction e, which is at most 0.125 rad in practice (the tangent turns by at most 0.25 rad
    // between knots), so that z = tan(turn) = across / along is at most tan(0.125) and the
    // arctangent's series is short; atan2 for a larger turn.
    const Scalar along = in.ex * x1 + in.ey * y1, across = in.ex * y1 - in.ey * x1;
    const Scalar turn =
        abs(across) <= Scalar(kSmallTangent) * along ? smallArctangent(across / along) : atan2(across, along);
    out.theta = in.theta + turn;
    out.kappa = X2 * r3;
    out.kappa_s = (X3 - Scalar(3) * X2 * g) * r4;
    out.kappa_ss = (X3p - Scalar(7) * X3 * g + X2 * (Scalar(18) * g * g - Scalar(3) * D2p * r2)) * r5;
    return out;
  }

  // The bound on |z| below which smallArctangent is exact: tan(0.125), rounded up.
  static constexpr double kSmallTangent = 0.1257;

  // atan(z) for |z| <= kSmallTangent: its alternating series to z^17, whose remainder (below
  // the next term, relative to z at most 0.1257^18 / 19 = 3.3e-18) is far below the rounding of
  // the result. The series in z^4, the even and the odd terms apart: two chains of 5 and 4 steps.
  static Scalar smallArctangent(const Scalar& z) noexcept {
    const Scalar z2 = z * z, z4 = z2 * z2;
    Scalar even(0), odd(0);  // sum of z^(4j) / (4j + 1) and of -z^(4j) / (4j + 3)
    for (int j = 4; j >= 0; --j) {
      even = Scalar(1.0 / (4 * j + 1)) + z4 * even;
      if (j < 4) odd = Scalar(-1.0 / (4 * j + 3)) + z4 * odd;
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
    const bool gentle = abs(theta_b - theta_.back()) <= Scalar(0.25);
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
  std::vector<Scalar> chord_;  // waypoints' chord parameters
  std::vector<Scalar> p_, s_;  // the arc-length table: parameter and arc length at each knot
  KnotGuide<Scalar> guide_;    // the table's knot below s, in O(1)
  // What evaluate() reads for the table's interval [s_k, s_k+1], together.
  struct Interval {
    Scalar s = Scalar(0);                   // s_k
    Scalar inverseWidth = Scalar(0);        // 1 / (s_k+1 - s_k)
    HermiteCoefficients hermite{};          // p(s) on the interval, in t = (s - s_k) / (s_k+1 - s_k)
    Scalar theta = Scalar(0);               // the tangent angle at the interval's middle, on theta_k's branch
    Scalar ex = Scalar(0), ey = Scalar(0);  // the unit tangent there
    std::size_t span = 0;                   // the spline's span that holds the interval
  };
  std::vector<Interval> intervals_;
  std::vector<Scalar> d1_, d2_;    // dp/ds and d^2p/ds^2 at each knot
  std::vector<Scalar> theta_;      // unwrapped tangent angle at each knot
  std::vector<Scalar> knotS_;      // arc length at the spline's knots
  std::vector<Scalar> waypointS_;  // arc length at each waypoint
};

using PathPoint = PathPointT<double>;
using SplinePath = SplinePathT<double>;

}  // namespace coopdyn
