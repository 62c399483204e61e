#pragma once
/// @file quintic_spline.hpp
/// @brief A C4 interpolating spline of degree 5 through points in R^Dim at
/// increasing parameter values, fitted by Eigen's Splines module
/// (`<unsupported/Eigen/Splines>`, Piegl and Tiller's global interpolation
/// with averaged knots), evaluated with its first four derivatives.
///
/// Why degree 5: a path's torques need M's position to be continuous to the
/// fourth derivative along the path (the tandem steering's acceleration
/// depends on the curvature's second derivative, docs/path_motion.md); a
/// spline of degree p with simple knots is C^(p-1).
///
/// Eigen fits the spline (knots, control points: the linear algebra). For
/// evaluation each knot span is converted once, at construction, to its
/// Taylor polynomial in p about the span's start (from Eigen's own
/// derivatives there), which is the same polynomial, and it and its four
/// derivatives are evaluated as polynomials with their own coefficients
/// (Estrin's scheme): no allocation, no exception, no division, a small
/// fraction of the cost of Eigen's general B-spline basis recursion at every
/// call. The tests compare the two.
///
/// Fewer than 6 points: the degree-(n-1) interpolating polynomial (Eigen, a
/// single span) is sampled at 6 parameters and refitted with degree 5, which
/// reproduces it exactly (one span: the quintic through 6 points of a
/// polynomial of lower degree is that polynomial).
///
/// Outside the parameter range the end spans' polynomials continue.

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <unsupported/Eigen/Splines>
#include <vector>

#include "coopdyn/core/errors.hpp"
#include "coopdyn/task/knot_search.hpp"

namespace coopdyn {

/// The value of a Dim-vector function and its first four derivatives with
/// respect to the parameter: column k is the k-th derivative.
template <typename Scalar, int Dim>
using SplineDerivativesT = Eigen::Matrix<Scalar, Dim, 5>;

/// C4 quintic interpolating spline through (p_k, y_k), k = 0 .. n-1 (n >= 2,
/// p strictly increasing). Construction allocates and throws
/// TrajectoryError for fewer than two points, non-increasing parameters or
/// non-finite values; evaluate() neither allocates nor throws.
template <typename Scalar, int Dim>
class QuinticSplineT {
 public:
  static constexpr int kDegree = 5;
  /// The most points a spline is fitted through: Eigen's global
  /// interpolation solves a dense n x n system (QR), O(n^3).
  static constexpr Eigen::Index kMaxPoints = 4000;
  using Point = Eigen::Matrix<Scalar, Dim, 1>;
  using Points = Eigen::Matrix<Scalar, Dim, Eigen::Dynamic>;
  using Parameters = Eigen::Matrix<Scalar, 1, Eigen::Dynamic>;
  using EigenSpline = Eigen::Spline<Scalar, Dim, kDegree>;

  QuinticSplineT() = default;

  /// @param p the points' parameters (any unit), strictly increasing, n >= 2
  /// @param y the points (Dim x n)
  QuinticSplineT(const Parameters& p, const Points& y) {
    const Eigen::Index n = p.size();
    if (n < 2 || y.cols() != n)
      throw TrajectoryError("spline: needs at least two points, one parameter each");
    for (Eigen::Index k = 0; k < n; ++k) {
      if (!std::isfinite(static_cast<double>(p(k))) || !y.col(k).allFinite())
        throw TrajectoryError("spline: point " + std::to_string(k) + " is not finite");
      if (k > 0 && !(p(k) > p(k - 1)))
        throw TrajectoryError("spline: parameter of point " + std::to_string(k) + " does not increase");
    }
    p0_ = p(0);
    range_ = p(n - 1) - p(0);
    if (n > kMaxPoints) {
      throw TrajectoryError("spline: " + std::to_string(n) + " points, more than " +
                            std::to_string(kMaxPoints) + " (Eigen's fit solves a dense n x n system)");
    }
    // Eigen's fit wants the parameters in [0, 1].
    const typename EigenSpline::KnotVectorType u = (p.array() - p0_) / range_;
    if (n >= kDegree + 1) {
      spline_ = Eigen::SplineFitting<EigenSpline>::Interpolate(y, kDegree, u);
    } else {
      using Low = Eigen::Spline<Scalar, Dim, Eigen::Dynamic>;
      const Low low = Eigen::SplineFitting<Low>::Interpolate(y, n - 1, u);
      Points y6(Dim, kDegree + 1);
      typename EigenSpline::KnotVectorType u6(kDegree + 1);
      for (int j = 0; j <= kDegree; ++j) {
        u6(j) = Scalar(j) / Scalar(kDegree);
        y6.col(j) = low(u6(j));
      }
      y6.col(0) = y.col(0);  // the ends exactly
      y6.col(kDegree) = y.col(n - 1);
      spline_ = Eigen::SplineFitting<EigenSpline>::Interpolate(y6, kDegree, u6);
    }
    // The distinct knots are the spans' ends (the end knots have multiplicity 6).
    const auto& knots = spline_.knots();
    for (Eigen::Index i = 0; i < knots.size(); ++i) {
      if (starts_.empty() || knots(i) > starts_.back()) starts_.push_back(knots(i));
    }
    // starts_ holds every distinct knot, 0 .. 1; each span [starts_[j], starts_[j+1]].
    const std::size_t spans = starts_.size() - 1;
    coefficients_.resize(spans);
    pStarts_.resize(spans + 1);
    for (std::size_t j = 0; j <= spans; ++j) pStarts_[j] = p0_ + starts_[j] * range_;
    for (std::size_t j = 0; j < spans; ++j) {
      // Eigen picks the span to the right of a knot, so these are the derivatives of span j at its start.
      const Eigen::Matrix<Scalar, Dim, kDegree + 1> d = spline_.template derivatives<kDegree>(starts_[j]);
      Coefficients& c = coefficients_[j];
      Scalar scale(1);
      for (int k = 0; k <= kDegree; ++k) {
        c.col(kValue + k) = d.col(k) * scale;  // a_k = c^(k)(start) / k!, in p: d/dp = (1/range) d/du
        scale /= range_ * Scalar(k + 1);
      }
      // The m-th derivative's Taylor coefficients a_k k! / (k - m)!, k = m .. 5: 6 - m columns from
      // `first` (kDerivative1 .. kDerivative4).
      for (int m = 1, first = kDerivative1; m < kDegree; first += kDegree + 1 - m, ++m) {
        for (int k = m; k <= kDegree; ++k) {
          int falling = 1;  // k! / (k - m)!
          for (int i = 0; i < m; ++i) falling *= k - i;
          c.col(first + k - m) = Scalar(falling) * c.col(kValue + k);
        }
      }
    }
  }

  /// Value and first four derivatives with respect to p at parameter p.
  SplineDerivativesT<Scalar, Dim> evaluate(const Scalar& p) const noexcept { return evaluate(p, span(p)); }

  /// The same on the polynomial of span j (0 .. spans() - 1; span(p) is the
  /// one evaluate(p) picks), continued beyond the span's ends: a caller that
  /// knows the span saves the search.
  SplineDerivativesT<Scalar, Dim> evaluate(const Scalar& p, std::size_t j) const noexcept {
    SplineDerivativesT<Scalar, Dim> out;
    for (int i = 0; i < Dim; ++i) {
      Scalar c[kDegree];
      evaluateComponent(p, j, i, c);
      for (int m = 0; m < kDegree; ++m) out(i, m) = c[m];
    }
    return out;
  }

  /// Component i (0 .. Dim - 1) of the value and of the first four
  /// derivatives at p on the polynomial of span j: out[m] is the m-th
  /// derivative. In scalars, for a caller that works in scalars.
  void evaluateComponent(const Scalar& p, std::size_t j, int i, Scalar* out) const noexcept {
    const Scalar t = p - pStarts_[j];
    const Coefficients& a = coefficients_[j];
    // The value and each derivative on its own coefficients in t = p - p_j (no multiplication by
    // a constant, no division), in Estrin's scheme: pairs a + b t, combined with t^2 and t^4, so
    // that the longest chain is three multiply-adds, not Horner's five.
    const Scalar t2 = t * t, t4 = t2 * t2;
    const auto c = [&a, i](int column) { return a(i, column); };
    out[0] = (c(kValue) + t * c(kValue + 1)) + t2 * (c(kValue + 2) + t * c(kValue + 3)) +
             t4 * (c(kValue + 4) + t * c(kValue + 5));
    out[1] = (c(kDerivative1) + t * c(kDerivative1 + 1)) +
             t2 * (c(kDerivative1 + 2) + t * c(kDerivative1 + 3)) + t4 * c(kDerivative1 + 4);
    out[2] =
        (c(kDerivative2) + t * c(kDerivative2 + 1)) + t2 * (c(kDerivative2 + 2) + t * c(kDerivative2 + 3));
    out[3] = (c(kDerivative3) + t * c(kDerivative3 + 1)) + t2 * c(kDerivative3 + 2);
    out[4] = c(kDerivative4) + t * c(kDerivative4 + 1);
  }

  /// The first derivative only (d y / d p).
  Point firstDerivative(const Scalar& p) const noexcept {
    const std::size_t j = span(p);
    const Scalar t = p - pStarts_[j];
    const Coefficients& a = coefficients_[j];
    constexpr int d = kDerivative1;
    return a.col(d) + t * (a.col(d + 1) + t * (a.col(d + 2) + t * (a.col(d + 3) + t * a.col(d + 4))));
  }

  /// The span whose polynomial evaluate(p) uses: the last knot at or below
  /// p, within 0 .. spans() - 1.
  std::size_t span(const Scalar& p) const noexcept {
    const std::size_t last = starts_.size() - 2;
    return std::min(last, lastKnotAtOrBelow(pStarts_, pStarts_.size(), p));
  }
  /// The number of spans (polynomial pieces).
  std::size_t spans() const noexcept { return coefficients_.size(); }

  /// The value only.
  Point operator()(const Scalar& p) const noexcept { return evaluate(p).col(0); }

  /// The knots' parameters (the spans' ends, in p), first to last.
  std::vector<Scalar> knots() const {
    std::vector<Scalar> out(starts_.size());
    for (std::size_t j = 0; j < starts_.size(); ++j) out[j] = p0_ + starts_[j] * range_;
    return out;
  }
  /// The first and the last parameter.
  Scalar front() const { return p0_; }
  /// The last parameter.
  Scalar back() const { return p0_ + range_; }
  /// Eigen's spline, in the normalised parameter u = (p - front()) / (back() - front()).
  const EigenSpline& eigenSpline() const { return spline_; }

 private:
  EigenSpline spline_;
  Scalar p0_ = Scalar(0), range_ = Scalar(1);
  std::vector<Scalar> starts_;   // distinct knots in u
  std::vector<Scalar> pStarts_;  // the same in p
  // Each span's Taylor coefficients in t = p - p_j: the value's 6 from column kValue, then those
  // of its first to fourth derivatives (5, 4, 3 and 2 columns), so that evaluation multiplies by
  // no constant.
  static constexpr int kValue = 0, kDerivative1 = kValue + 6, kDerivative2 = kDerivative1 + 5,
                       kDerivative3 = kDerivative2 + 4, kDerivative4 = kDerivative3 + 3;
  using Coefficients = Eigen::Matrix<Scalar, Dim, kDerivative4 + 2>;
  std::vector<Coefficients, Eigen::aligned_allocator<Coefficients>> coefficients_;
};

}  // namespace coopdyn
