// The exact two-variable programs (plan/polygon_projection.hpp) against an
// independent method: every vertex of the polygon, as the intersection of
// two rows that meets all the others, and the least and greatest y over them.

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "coopdyn/plan/polygon_projection.hpp"
#include "coopdyn/plan/stage_constraints.hpp"

using coopdyn::plan::Interval;
using coopdyn::plan::Line;
using coopdyn::plan::LinearRow;
using coopdyn::plan::LinePolygon;
using coopdyn::plan::LineSpan;
using coopdyn::plan::projectOntoY;
using coopdyn::plan::projectRows;
using coopdyn::plan::zRange;

namespace {

// The projection by vertex enumeration, O(n^3): the polygon is bounded by
// the box rows every test adds, so it is the hull of its vertices.
Interval byVertices(const std::vector<LinearRow>& rows) {
  Interval out{std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
  for (std::size_t i = 0; i < rows.size(); ++i) {
    for (std::size_t j = i + 1; j < rows.size(); ++j) {
      const double det = rows[i].p * rows[j].q - rows[i].q * rows[j].p;
      if (std::abs(det) < 1e-12) continue;
      const double z = (rows[i].r * rows[j].q - rows[i].q * rows[j].r) / det;
      const double y = (rows[i].p * rows[j].r - rows[i].r * rows[j].p) / det;
      bool inside = true;
      for (const LinearRow& row : rows) {
        if (row.p * z + row.q * y > row.r + 1e-9 * (1.0 + std::abs(row.r))) inside = false;
      }
      if (inside) {
        out.lo = std::min(out.lo, y);
        out.hi = std::max(out.hi, y);
      }
    }
  }
  return out;
}

}  // namespace

TEST_CASE("projectOntoY equals vertex enumeration on random polygons", "[plan][lp]") {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> coefficient(-1.0, 1.0), offset(-0.3, 1.0);
  int feasible = 0, infeasible = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    const int n = 2 + trial % 40;
    std::vector<LinearRow> rows;
    for (int k = 0; k < n; ++k) rows.push_back({coefficient(rng), coefficient(rng), offset(rng)});
    // Sometimes rows without z, or nearly so (the projection's own branch).
    if (trial % 7 == 0) rows.push_back({0.0, coefficient(rng), offset(rng)});
    // The box |z| <= 10 (rows), 0 <= y <= 5 (the bounds).
    rows.insert(rows.end(), {{1.0, 0.0, 10.0}, {-1.0, 0.0, 10.0}});
    std::vector<LinearRow> all = rows;
    all.insert(all.end(), {{0.0, 1.0, 5.0}, {0.0, -1.0, 0.0}});
    const Interval reference = byVertices(all);
    std::vector<Line> scratch(rows.size());
    const Interval got = projectRows(rows.data(), static_cast<int>(rows.size()), 0.0, 5.0, scratch.data());
    INFO("trial " << trial << ", " << n << " rows");
    if (reference.empty()) {
      ++infeasible;
      CHECK(got.empty());
    } else {
      ++feasible;
      REQUIRE_FALSE(got.empty());
      CHECK(got.lo == Approx(reference.lo).margin(1e-10));
      CHECK(got.hi == Approx(reference.hi).margin(1e-10));
    }
  }
  // Both kinds of answer were exercised.
  CHECK(feasible > 500);
  CHECK(infeasible > 100);
}

TEST_CASE("projectOntoY: a triangle by hand, and zRange at a fixed y", "[plan][lp]") {
  // z >= 0, y >= 0, z + y <= 1: y in [0, 1]; at y = 0.25, z in [0, 0.75].
  const LinearRow rows[3] = {{-1.0, 0.0, 0.0}, {0.0, -1.0, 0.0}, {1.0, 1.0, 1.0}};
  Line scratch[3];
  const Interval y = projectRows(rows, 3, -10.0, 10.0, scratch);
  CHECK(y.lo == Approx(0.0).margin(1e-15));
  CHECK(y.hi == Approx(1.0).epsilon(1e-15));
  // The same polygon as lines: z >= 0, z <= 1 - y, and y >= 0 alone.
  const Line upper{1.0, -1.0}, lower{0.0, 0.0};
  LinePolygon polygon;
  polygon.upper[0] = LineSpan{&upper, 1};
  polygon.lower[0] = LineSpan{&lower, 1};
  polygon.yLo = 0.0;
  const Interval z = zRange(polygon, 0.25);
  CHECK(z.lo == Approx(0.0).margin(1e-15));
  CHECK(z.hi == Approx(0.75).epsilon(1e-15));
  CHECK(projectOntoY(polygon, -10.0, 10.0).hi == Approx(1.0).epsilon(1e-15));
  // Cut by y >= 2 (a bound): empty.
  CHECK(projectRows(rows, 3, 2.0, 10.0, scratch).empty());
  // A wedge z >= y, z <= 2 - y: y <= 1 (the lines meet at (1, 1)).
  const LinearRow wedge[2] = {{-1.0, 1.0, 0.0}, {1.0, 1.0, 2.0}};
  const Interval w = projectRows(wedge, 2, -3.0, 3.0, scratch);
  CHECK(w.lo == Approx(-3.0));
  CHECK(w.hi == Approx(1.0).epsilon(1e-15));
}

using namespace coopdyn;
using namespace coopdyn::plan;

namespace {

// The ground-force layout of the pinned beam: 4 torques, then Fx and Fy of the 4 wheels.
struct ForceRows {
  static constexpr int kTorque = 0;
  static constexpr int kFx = 4;
  static constexpr int kFy = 8;
  static constexpr bool kHasGroundForces = true;
};

// The range of u at x of the rows, by their lines.
Interval uRange(const std::vector<ConstraintRow>& rows, int count, double x) {
  std::vector<Line> upper, lower;
  double yLo = -1e300, yHi = 1e300;
  for (int k = 0; k < count; ++k) {
    Line line{0.0, 0.0};
    const RowKind kind = toLine(LinearRow{rows[k].p, rows[k].q, rows[k].r}, line, yLo, yHi);
    if (kind == RowKind::kUpper) upper.push_back(line);
    if (kind == RowKind::kLower) lower.push_back(line);
  }
  LinePolygon polygon;
  polygon.upper[0] = LineSpan{upper.data(), static_cast<int>(upper.size())};
  polygon.lower[0] = LineSpan{lower.data(), static_cast<int>(lower.size())};
  return zRange(polygon, x);
}

}  // namespace

TEST_CASE("the friction polygon's directions are cos and sin of their angles; opposite ones negated exactly",
          "[plan]") {
  PlanLimits limits;
  limits.tau_max.setConstant(0.5);
  limits.mu = 0.05;
  for (const int facets : {3, 7, 8, 32, 64}) {
    limits.friction_facets = facets;
    const FrictionPolygon polygon(limits);
    double worst = 0.0;
    for (int k = 0; k < facets; ++k) {
      const double angle = 2.0 * EIGEN_PI * k / facets, vertex = 2.0 * EIGEN_PI * (k + 0.5) / facets;
      worst = std::max({worst, std::abs(polygon.cosine[k] - std::cos(angle)),
                        std::abs(polygon.sine[k] - std::sin(angle)),
                        std::abs(polygon.vertexCosine[k] - std::cos(vertex)),
                        std::abs(polygon.vertexSine[k] - std::sin(vertex))});
    }
    INFO(facets << " facets: worst difference from std::cos and std::sin " << worst);
    CHECK(worst <= 4 * std::numeric_limits<double>::epsilon());
    CHECK(polygon.independentFacets() == (facets % 2 == 0 ? facets / 2 : facets));
    for (int k = polygon.independentFacets(); k < facets; ++k) {
      const int o = k - polygon.independentFacets();
      CHECK(polygon.cosine[k] == -polygon.cosine[o]);
      CHECK(polygon.sine[k] == -polygon.sine[o]);
      CHECK(polygon.vertexCosine[k] == -polygon.vertexCosine[o]);
      CHECK(polygon.vertexSine[k] == -polygon.vertexSine[o]);
    }
  }
}

TEST_CASE("the friction facets left out bound u nowhere on the range of x, and only there", "[plan]") {
  // Every facet's row against the rows kept for x in [0, xHi]: the same range of u at every x
  // of [0, xHi] (each bound equal to rounding), on random forces F = A u + B x + C.
  PlanLimits limits;
  limits.tau_max.setConstant(0.5);
  limits.mu = 0.05;
  const WheelVector loads(40.0, 45.0, 50.0, 0.0);  // the last wheel without load
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  int keptRows = 0, allRows = 0, differsOutside = 0;
  double worst = 0.0;
  for (const int facets : {3, 8, 32, 64}) {
    limits.friction_facets = facets;
    const FrictionPolygon polygon(limits);
    const int capacity = rowsPerStage(limits, true, Discretization::kCollocation);
    std::vector<ConstraintRow> every(capacity), kept(capacity);
    for (int trial = 0; trial < 200; ++trial) {
      PathCoefficientsT<12> k;
      k.a = Eigen::Matrix<double, 12, 1>::Random() * 10.0;
      k.b = Eigen::Matrix<double, 12, 1>::Random() * 10.0;
      k.c = Eigen::Matrix<double, 12, 1>::Random() * 2.0;
      if (trial % 10 == 0) k.b.setZero();  // t constant in x
      const double xHi = 0.1 + std::abs(U(rng)) * 4.0;
      const int n = appendConstraintRows<ForceRows>(k, limits, polygon, loads, 0.0, every.data());
      const int m = appendConstraintRows<ForceRows>(k, limits, polygon, loads, 0.0, kept.data(), 0.0, xHi);
      allRows += n;
      keptRows += m;
      for (int j = 0; j <= 50; ++j) {
        const double x = xHi * j / 50.0;
        const Interval a = uRange(every, n, x), b = uRange(kept, m, x);
        worst = std::max({worst, std::abs(a.lo - b.lo) / (1.0 + std::abs(a.lo)),
                          std::abs(a.hi - b.hi) / (1.0 + std::abs(a.hi))});
      }
      // Negative control: far beyond xHi a left-out facet may bound u.
      const Interval a = uRange(every, n, 100.0 * xHi + 100.0), b = uRange(kept, m, 100.0 * xHi + 100.0);
      if (a.lo != b.lo || a.hi != b.hi) ++differsOutside;
    }
  }
  INFO("rows kept " << keptRows << " of " << allRows << ", worst difference " << worst
                    << ", differing far outside the range in " << differsOutside << " of 800");
  CHECK(worst < 1e-12);
  CHECK(keptRows < allRows / 2);
  CHECK(differsOutside > 20);
}
