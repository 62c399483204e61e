#pragma once
/// @file path.hpp
/// @brief The path of point M from the profiles v(t), omega(t)
/// (docs/model.md, "The paper's task"):
///   x_M_dot = v cos theta,  y_M_dot = v sin theta,  theta_dot = omega.
///
/// theta(t) = theta_0 + int_0^t omega is exact (the closed-form integral of
/// the piecewise polynomial omega, velocity_profile.hpp). x_M, y_M have no
/// closed form; they come from a composite 6-point Gauss-Legendre quadrature
/// over the pieces between the profiles' breakpoints. Inside a piece the
/// integrand is analytic (polynomials inside cos/sin), so the rule converges
/// fast; across a breakpoint it is only C2, which is why the quadrature never
/// straddles one. The integral at every breakpoint is tabulated once, so an
/// evaluation at any t integrates at most one piece.

#include <algorithm>
#include <array>
#include <cmath>

#include <Eigen/Core>

#include "coopdyn/velocity_profile.hpp"

namespace coopdyn {

/// The largest number of breakpoints (0, the two profiles' segment ends).
constexpr int kMaxBreakpoints = 2 * kMaxProfileSegments + 1;

/// The sorted, distinct breakpoints of one or two profiles, starting at t = 0.
template <typename Scalar>
struct BreakpointsT {
  std::array<Scalar, kMaxBreakpoints> t{};  ///< t[0] = 0 < t[1] < ... (s)
  int count = 0;

  /// Index of the piece [t[i], t[i+1]) holding t (t >= t[count-1] gives count-1; t < 0 gives 0).
  int piece(const Scalar& time) const {
    int lo = 0, hi = count - 1;
    while (lo < hi) {
      const int mid = (lo + hi + 1) / 2;
      if (t[mid] <= time) lo = mid; else hi = mid - 1;
    }
    return lo;
  }
};

/// The merged breakpoints of two profiles (the segment ends of both, and 0).
template <typename Scalar>
BreakpointsT<Scalar> mergedBreakpoints(const VelocityProfileT<Scalar>& a, const VelocityProfileT<Scalar>& b) {
  BreakpointsT<Scalar> out;
  out.t[0] = Scalar(0);
  out.count = 1;
  int i = 0, j = 0;
  const auto endOf = [](const VelocityProfileT<Scalar>& p, int k) {
    return p.segmentStart(k) + p.segment(k).duration;
  };
  while (i < a.size() || j < b.size()) {
    Scalar next;
    if (j >= b.size() || (i < a.size() && endOf(a, i) <= endOf(b, j))) {
      next = endOf(a, i++);
    } else {
      next = endOf(b, j++);
    }
    if (next > out.t[out.count - 1]) out.t[out.count++] = next;
  }
  return out;
}

/// int_a^b f (an N-vector) by composite 6-point Gauss-Legendre with
/// ceil(|b - a| / maxStep) equal subintervals; f: Scalar -> Matrix<Scalar, N, 1>.
/// Exact for polynomials of degree 11 on each subinterval.
template <int N, typename Scalar, typename F>
Eigen::Matrix<Scalar, N, 1> gaussLegendre(const F& f, const Scalar& a, const Scalar& b,
                                          const Scalar& maxStep) {
  using std::abs;
  using std::ceil;
  static constexpr double kNode[3] = {0.2386191860831969086305017, 0.6612093864662645136613996,
                                      0.9324695142031520278123016};
  static constexpr double kWeight[3] = {0.4679139345726910473898703, 0.3607615730481386075698335,
                                        0.1713244923791703450402961};
  Eigen::Matrix<Scalar, N, 1> sum = Eigen::Matrix<Scalar, N, 1>::Zero();
  const double span = scalarValue(Scalar(abs(b - a)));
  if (span == 0.0) return sum;
  const int n = std::max(1, static_cast<int>(std::ceil(span / scalarValue(maxStep))));
  const Scalar h = (b - a) / Scalar(n);
  for (int k = 0; k < n; ++k) {
    const Scalar mid = a + h * (Scalar(k) + Scalar(0.5));
    for (int i = 0; i < 3; ++i) {
      const Scalar d = h * Scalar(0.5 * kNode[i]);
      sum += Scalar(kWeight[i]) * (f(Scalar(mid - d)) + f(Scalar(mid + d)));
    }
  }
  return sum * (h / Scalar(2));
}

/// int_0^t f for any t, with f smooth between the given breakpoints: the
/// integral at each breakpoint is tabulated at construction, evaluation adds
/// one Gauss-Legendre pass over the part of one piece. Fixed-size, no
/// allocation. f: Scalar -> Matrix<Scalar, N, 1>, stored by value.
template <typename Scalar, int N, typename F>
class PiecewiseIntegralT {
 public:
  using Vector = Eigen::Matrix<Scalar, N, 1>;

  /// @param maxStep the longest quadrature subinterval (s)
  PiecewiseIntegralT(const F& f, const BreakpointsT<Scalar>& breaks, const Scalar& maxStep)
      : f_(f), breaks_(breaks), maxStep_(maxStep) {
    knots_[0] = Vector::Zero();
    for (int i = 1; i < breaks_.count; ++i) {
      knots_[i] = knots_[i - 1] + gaussLegendre<N>(f_, breaks_.t[i - 1], breaks_.t[i], maxStep_);
    }
  }

  /// int_0^t f (N).
  Vector operator()(const Scalar& t) const {
    const int i = t < Scalar(0) ? 0 : breaks_.piece(t);
    return knots_[i] + gaussLegendre<N>(f_, breaks_.t[i], t, maxStep_);
  }

  const F& integrand() const { return f_; }
  const BreakpointsT<Scalar>& breakpoints() const { return breaks_; }

 private:
  F f_;
  BreakpointsT<Scalar> breaks_;
  Scalar maxStep_;
  std::array<Vector, kMaxBreakpoints> knots_{};
};

/// M's path at one time: position, heading and the profiles with their derivatives.
template <typename Scalar>
struct PathSampleT {
  Scalar x;                        ///< x_M (m)
  Scalar y;                        ///< y_M (m)
  Scalar theta;                    ///< path heading (rad)
  ProfileSampleT<Scalar> v;        ///< v, v_dot, v_ddot (m/s, m/s^2, m/s^3)
  ProfileSampleT<Scalar> omega;    ///< omega = theta_dot, theta_ddot, theta_dddot (rad/s, ...)
};

/// The velocity of M along the path, [v cos theta, v sin theta] (m/s).
template <typename Scalar>
struct PathVelocityT {
  VelocityProfileT<Scalar> v;
  VelocityProfileT<Scalar> omega;
  Scalar theta0;
  Scalar heading(const Scalar& t) const { return theta0 + omega.integral(t); }
  Eigen::Matrix<Scalar, 2, 1> operator()(const Scalar& t) const {
    using std::cos;
    using std::sin;
    const Scalar speed = v.evaluate(t).value;
    const Scalar th = heading(t);
    return Eigen::Matrix<Scalar, 2, 1>(speed * cos(th), speed * sin(th));
  }
};

/// The path of M from v(t), omega(t) and the start pose (x_0, y_0, theta_0).
template <typename Scalar>
class PathT {
 public:
  /// @param maxStep the longest quadrature subinterval (s); the default 0.5 s
  ///   keeps the position error far below 1e-9 m for tasks like the default.
  PathT(const VelocityProfileT<Scalar>& v, const VelocityProfileT<Scalar>& omega, const Scalar& x0,
        const Scalar& y0, const Scalar& theta0, const Scalar& maxStep = Scalar(0.5))
      : start_(x0, y0), position_(PathVelocityT<Scalar>{v, omega, theta0}, mergedBreakpoints(v, omega), maxStep) {}

  /// theta(t) (rad), exact.
  Scalar heading(const Scalar& t) const { return position_.integrand().heading(t); }
  /// (x_M, y_M)(t) (m), by quadrature.
  Eigen::Matrix<Scalar, 2, 1> position(const Scalar& t) const { return start_ + position_(t); }
  /// Everything at time t.
  PathSampleT<Scalar> evaluate(const Scalar& t) const {
    const Eigen::Matrix<Scalar, 2, 1> xy = position(t);
    return {xy(0), xy(1), heading(t), speedProfile().evaluate(t), turnRateProfile().evaluate(t)};
  }
  const VelocityProfileT<Scalar>& speedProfile() const { return position_.integrand().v; }
  const VelocityProfileT<Scalar>& turnRateProfile() const { return position_.integrand().omega; }
  const BreakpointsT<Scalar>& breakpoints() const { return position_.breakpoints(); }

 private:
  Eigen::Matrix<Scalar, 2, 1> start_;
  PiecewiseIntegralT<Scalar, 2, PathVelocityT<Scalar>> position_;
};

using Breakpoints = BreakpointsT<double>;
using PathSample = PathSampleT<double>;
using Path = PathT<double>;

}  // namespace coopdyn
