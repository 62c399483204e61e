#pragma once
/// @file stage_constraints.hpp
/// @brief The constraints of each gridpoint of a plan as rows in
/// (u, x) = (s_ddot, s_dot^2) (docs/planning.md, "The grid"):
///   p u + q x <= r,
/// each row divided by its limit, so that r is about 1 and a row's slack is
/// relative. Two discretisations of Pham and Pham (2018), Section VI:
/// - collocation: the constraints of gridpoint i at (u_i, x_i);
/// - first-order interpolation: those and the constraints of gridpoint
///   i + 1 at (u_i, x_i + 2 delta_i u_i), i.e. with a + 2 delta_i b in place
///   of a.
/// The wheel-speed limit is a bound on x alone, x <= (wheel_speed_max /
/// max_ij |q_N_ij'|)^2, kept apart from the rows.

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

#include "coopdyn/plan/limits.hpp"
#include "coopdyn/plan/path_coefficients.hpp"
#include "coopdyn/plan/polygon_projection.hpp"

namespace coopdyn {
namespace plan {

/// How the constraints between gridpoints are discretised.
enum class Discretization {
  kCollocation,    ///< each gridpoint's own constraints
  kInterpolation,  ///< and the next gridpoint's, reached with constant s_ddot
};

/// "collocation" or "interpolation".
inline const char* discretizationName(Discretization d) {
  return d == Discretization::kCollocation ? "collocation" : "interpolation";
}

/// The largest squared path speed a plan considers ((m/s)^2): 100 m/s, where
/// no limit bounds the speed (a straight run without --wheel_speed_max).
constexpr double kMaxSquaredSpeed = 1e4;

/// One constraint row p u + q x <= r of a stage, and the limit it stands for.
struct ConstraintRow {
  double p;  ///< per unit of s_ddot (1 / (m/s^2))
  double q;  ///< per unit of s_dot^2 (1 / (m/s)^2)
  double r;  ///< 1 - (the quantity at rest) / limit
  ActiveLimit limit;
};

/// The directions of the friction polygon's facets, cos and sin of 2 pi k / n,
/// its inradius per unit circumradius, cos(pi / n), and its vertices on the
/// unit circle, vertex k between facets k and k + 1 at angle 2 pi (k + 1/2) / n:
/// computed once. For an even n the second half is the first negated (facet
/// k + n/2 faces away from facet k, to the last bit), so that the facet
/// selection computes half of the facets' products and negates them for the
/// others.
struct FrictionPolygon {
  int facets = 0;
  double inscribed = 1.0;
  std::array<double, kMaxFrictionFacets> cosine{};
  std::array<double, kMaxFrictionFacets> sine{};
  std::array<double, kMaxFrictionFacets> vertexCosine{};
  std::array<double, kMaxFrictionFacets> vertexSine{};

  /// The facets' cosines and sines for limits.friction_facets (<= kMaxFrictionFacets).
  explicit FrictionPolygon(const PlanLimits& limits)
      : facets(limits.hasFriction() ? limits.friction_facets : 0) {
    if (facets == 0) return;
    inscribed = std::cos(EIGEN_PI / facets);
    const int computed = independentFacets();
    for (int k = 0; k < computed; ++k) {
      cosine[k] = std::cos(2.0 * EIGEN_PI * k / facets);
      sine[k] = std::sin(2.0 * EIGEN_PI * k / facets);
      vertexCosine[k] = std::cos(2.0 * EIGEN_PI * (k + 0.5) / facets);
      vertexSine[k] = std::sin(2.0 * EIGEN_PI * (k + 0.5) / facets);
    }
    for (int k = computed; k < facets; ++k) {
      cosine[k] = -cosine[k - computed];
      sine[k] = -sine[k - computed];
      vertexCosine[k] = -vertexCosine[k - computed];
      vertexSine[k] = -vertexSine[k - computed];
    }
  }

  /// The facets whose directions are computed, 0 .. independentFacets() - 1: n / 2 for an even
  /// n, where facet k + n/2 is facet k negated; all n for an odd n (no facet has an opposite).
  int independentFacets() const noexcept { return facets % 2 == 0 ? facets / 2 : facets; }
};

namespace detail {

/// Which facets of one wheel's friction polygon can bound u for some x in
/// [xLo, xHi] (docs/planning.md, "The friction polygon's facets"). The
/// wheel's force, per unit of its capacity, is F = A u + B x + C; facet k
/// reads n_k . F <= cos(pi / n). With A . n_k > 0 it bounds u from above, by
/// the line where F(u, x) leaves the polygon through facet k; two such
/// facets' lines cross where F's line {F(u, x) : u} passes through their
/// common vertex V, i.e. where t(x) = A x (B x + C) equals A x V. Along the
/// facets that face A those values A x V rise with the vertex's angle, so
/// the least of their lines is a chain in that order: facet k is the bound
/// for t(x) between A x (its two vertices), the first and the last facet of
/// the chain beyond. Over [xLo, xHi], t runs between t(xLo) and t(xHi), and
/// only the facets whose stretch meets that range can bound u there: the
/// others are dropped, exactly (a margin of rounding keeps the ties). The
/// facets that face away from A bound u from below, in the same way; those
/// along A (no u) bound x and are kept. keep[k] is set for each facet kept.
inline void frictionFacetsToKeep(const FrictionPolygon& polygon, double ax, double ay, double bx, double by,
                                 double cx, double cy, double r, double xLo, double xHi,
                                 bool* keep) noexcept {
  const int n = polygon.facets;
  // kind[1 + k]: +1 when facet k bounds u from above, -1 from below, 0 when its row may have no
  // u for toLine() (|p| within a band that holds every such row: such facets are kept); w[1 + k]
  // = A x V at vertex k (between facets k and k + 1). Both padded with their cyclic neighbours.
  int kind[kMaxFrictionFacets + 2];
  double w[kMaxFrictionFacets + 2];
  const double radius = r / polygon.inscribed;  // the vertices' circle: 1, or 0 without load
  const double band =
      kZeroCoefficient * (1.0 + std::abs(bx) + std::abs(by) + std::abs(r) + std::abs(cx) + std::abs(cy));
  // For an even n, facet and vertex k + n/2 are k's negated (FrictionPolygon), so are their p and
  // A x V, exactly: negation commutes with the products and the difference, and the band is symmetric.
  const int computed = polygon.independentFacets();
  for (int k = 0; k < computed; ++k) {
    const double p = polygon.cosine[k] * ax + polygon.sine[k] * ay;
    kind[1 + k] = static_cast<int>(p > band) - static_cast<int>(p < -band);
    w[1 + k] = radius * (ax * polygon.vertexSine[k] - ay * polygon.vertexCosine[k]);
  }
  for (int k = computed; k < n; ++k) {
    kind[1 + k] = -kind[1 + k - computed];
    w[1 + k] = -w[1 + k - computed];
  }
  kind[0] = kind[n];
  kind[n + 1] = kind[1];
  w[0] = w[n];
  const double tc = ax * cy - ay * cx, tb = ax * by - ay * bx;
  const double tLo = tc + tb * xLo, tHi = tc + tb * xHi;
  double t1 = std::min(tLo, tHi), t2 = std::max(tLo, tHi);
  const double margin = 1e-9 * (std::abs(t1) + std::abs(t2) + radius * (std::abs(ax) + std::abs(ay)));
  t1 -= margin;
  t2 += margin;
  for (int k = 0; k < n; ++k) {
    // Facet k's stretch of t lies between w[k] (its first vertex) and w[1 + k] (its second):
    // rising for an upper line, falling for a lower one; the chain's ends reach on to infinity.
    // Bitwise, not short-circuit: the outcomes follow the facets' angles, which no branch predicts.
    const int own = kind[1 + k];
    const bool first = kind[k] != own, last = kind[2 + k] != own;
    const double w0 = w[k], w1 = w[1 + k];
    const bool upper = ((w1 >= t1) | last) & ((w0 <= t2) | first);
    const bool lower = ((w0 >= t1) | first) & ((w1 <= t2) | last);
    keep[k] = (own == 0) | ((own > 0) & upper) | ((own < 0) & lower);
  }
}

}  // namespace detail

/// The rows of one model's quantities at one gridpoint; `shift` is 0 for the
/// gridpoint's own constraints and 2 delta_i for the next gridpoint's under
/// interpolation. Appends to `out` and returns the number of rows written
/// (at most 8 + 4 limits.friction_facets). With a finite range [xLo, xHi] of
/// x ((m/s)^2), a friction facet that bounds u nowhere on it is left out
/// (detail::frictionFacetsToKeep): the rows then describe the same set for x
/// in that range. Allocation-free.
template <typename Quantities, int Size>
int appendConstraintRows(const PathCoefficientsT<Size>& k, const PlanLimits& limits,
                         const FrictionPolygon& polygon, const WheelVector& loads, double shift,
                         ConstraintRow* out, double xLo = -std::numeric_limits<double>::infinity(),
                         double xHi = std::numeric_limits<double>::infinity()) noexcept {
  int n = 0;
  for (int w = 0; w < kNumWheels; ++w) {
    const double tau = limits.tau_max(w);
    if (!std::isfinite(tau)) continue;
    const int i = Quantities::kTorque + w;
    const double p = (k.a(i) + shift * k.b(i)) / tau, q = k.b(i) / tau, c = k.c(i) / tau;
    out[n++] = ConstraintRow{p, q, 1.0 - c, ActiveLimit{LimitKind::kTorque, w}};
    out[n++] = ConstraintRow{-p, -q, 1.0 + c, ActiveLimit{LimitKind::kTorque, w}};
  }
  if constexpr (Quantities::kHasGroundForces) {
    for (int w = 0; w < kNumWheels && polygon.facets > 0; ++w) {
      const double capacity = limits.mu * loads(w);
      // A wheel without load may carry no force: its rows read 0 <= 0.
      const double scale = capacity > 0.0 ? 1.0 / capacity : 1.0;
      const int ix = Quantities::kFx + w, iy = Quantities::kFy + w;
      const double ax = (k.a(ix) + shift * k.b(ix)) * scale, ay = (k.a(iy) + shift * k.b(iy)) * scale;
      const double bx = k.b(ix) * scale, by = k.b(iy) * scale, cx = k.c(ix) * scale, cy = k.c(iy) * scale;
      const double r = capacity * scale * polygon.inscribed;
      bool keep[kMaxFrictionFacets];
      if (std::isfinite(xLo) && std::isfinite(xHi)) {
        detail::frictionFacetsToKeep(polygon, ax, ay, bx, by, cx, cy, r, xLo, xHi, keep);
      } else {
        std::fill(keep, keep + polygon.facets, true);
      }
      for (int f = 0; f < polygon.facets; ++f) {
        if (!keep[f]) continue;
        const double c = polygon.cosine[f], sn = polygon.sine[f];
        out[n++] = ConstraintRow{c * ax + sn * ay, c * bx + sn * by, r - (c * cx + sn * cy),
                                 ActiveLimit{LimitKind::kFriction, w}};
      }
    }
  }
  return n;
}

/// The constraints of every gridpoint of a plan: storage allocated once
/// (resize()), then filled per gridpoint without allocation. Each stage keeps
/// its rows (what each limit is, for the active limit) and the same rows as
/// lines bounding u (polygon_projection.hpp): upper lines from the front of
/// its block, lower lines from the back.
struct StageGrid {
  std::vector<double> s;               ///< gridpoints s_0 = 0 < ... < s_{n-1} = L (m)
  std::vector<ConstraintRow> rows;     ///< rowsPerStage rows per gridpoint, rowCount[i] used
  std::vector<int> rowCount;           ///< rows of gridpoint i
  std::vector<Line> lines;             ///< rowsPerStage lines per gridpoint
  std::vector<int> upperCount;         ///< upper lines of gridpoint i
  std::vector<int> lowerCount;         ///< lower lines of gridpoint i
  std::vector<double> xLo;             ///< the bound on x from rows without u, and 0 ((m/s)^2)
  std::vector<double> xHi;             ///< the bound on x from rows without u, and xMax ((m/s)^2)
  std::vector<double> xMax;            ///< the wheel-speed bound on x of gridpoint i ((m/s)^2)
  std::vector<ActiveLimit> xMaxLimit;  ///< what sets xMax[i]: the wheel-speed limit of a wheel, or none
  int rowsPerStage = 0;

  /// Allocates storage for `gridpoints` gridpoints of at most `rowsPerStage`
  /// rows (no allocation when the sizes are those of the last call); keeps s.
  void resize(int gridpoints, int rowsPerStageCapacity) {
    rowsPerStage = rowsPerStageCapacity;
    const std::size_t n = static_cast<std::size_t>(gridpoints);
    s.resize(n);
    rows.resize(n * rowsPerStage);
    lines.resize(n * rowsPerStage);
    rowCount.assign(n, 0);
    upperCount.assign(n, 0);
    lowerCount.assign(n, 0);
    xLo.assign(n, 0.0);
    xHi.assign(n, kMaxSquaredSpeed);
    xMax.assign(n, kMaxSquaredSpeed);
    xMaxLimit.assign(n, ActiveLimit{});
  }
  /// The number of gridpoints.
  int size() const noexcept { return static_cast<int>(s.size()); }
  /// delta_i = s_{i+1} - s_i (m).
  double delta(int i) const noexcept { return s[i + 1] - s[i]; }
  /// Stage i's constraint rows (rowsPerStage of them).
  const ConstraintRow* stageRows(int i) const noexcept {
    return rows.data() + static_cast<std::size_t>(i) * rowsPerStage;
  }
  /// Stage i's constraint rows (rowsPerStage of them), writable.
  ConstraintRow* stageRows(int i) noexcept {
    return rows.data() + static_cast<std::size_t>(i) * rowsPerStage;
  }

  /// Turns the rows of gridpoint i (rowCount[i] of them, and xMax[i]) into
  /// its lines and bounds on x. Allocation-free.
  void finishStage(int i) noexcept {
    Line* block = lines.data() + static_cast<std::size_t>(i) * rowsPerStage;
    const ConstraintRow* r = stageRows(i);
    int nUpper = 0, nLower = 0;
    double lo = 0.0, hi = xMax[i];
    for (int k = 0; k < rowCount[i]; ++k) {
      Line line{0.0, 0.0};
      const RowKind kind = toLine(LinearRow{r[k].p, r[k].q, r[k].r}, line, lo, hi);
      if (kind == RowKind::kUpper) block[nUpper++] = line;
      if (kind == RowKind::kLower) block[rowsPerStage - ++nLower] = line;
    }
    upperCount[i] = nUpper;
    lowerCount[i] = nLower;
    xLo[i] = lo;
    xHi[i] = hi;
  }

  /// The polygon of gridpoint i in (u, x), with extra upper and lower lines.
  LinePolygon polygon(int i, LineSpan extraUpper = {}, LineSpan extraLower = {}) const noexcept {
    const Line* block = lines.data() + static_cast<std::size_t>(i) * rowsPerStage;
    LinePolygon p;
    p.upper[0] = LineSpan{block, upperCount[i]};
    p.upper[1] = extraUpper;
    p.lower[0] = LineSpan{block + rowsPerStage - lowerCount[i], lowerCount[i]};
    p.lower[1] = extraLower;
    p.yLo = xLo[i];
    p.yHi = xHi[i];
    return p;
  }
};

/// The rows per gridpoint a discretisation needs at most.
inline int rowsPerStage(const PlanLimits& limits, bool hasGroundForces, Discretization d) {
  const int one =
      2 * kNumWheels + (hasGroundForces && limits.hasFriction() ? kNumWheels * limits.friction_facets : 0);
  return d == Discretization::kInterpolation ? 2 * one : one;
}

}  // namespace plan
}  // namespace coopdyn
