// The path through waypoints (spline_path.hpp, quintic_spline.hpp): the
// power-form evaluation against Eigen's own B-spline evaluation, a path
// point against the closed forms of Eigen's derivatives, theta against atan2 of
// the tangent to a few roundings, interpolation
// of the waypoints, the arc length against an independent chord sum of Eigen's
// spline, theta, kappa, kappa', kappa'' against central differences, C4
// continuity across the knots (with a negative control: the fifth derivative
// does jump there), and the refused waypoint lists.

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "coopdyn/task/spline_path.hpp"

using namespace coopdyn;

namespace {

// An irregular route: a slalom with uneven spacing.
Eigen::Matrix2Xd slalom() {
  Eigen::Matrix2Xd w(2, 11);
  w << 0.0, 1.0, 2.2, 3.0, 4.1, 5.0, 6.3, 7.0, 7.6, 8.5, 9.0,  //
      0.0, 0.3, 1.0, 1.1, 0.4, -0.5, -0.6, 0.2, 1.2, 1.9, 2.0;
  return w;
}

// The length of Eigen's spline (in its own evaluation) between normalised
// parameters u0 < u1 by chord sums on 2^n and 2^(n+1) pieces with one
// Richardson step (error O(h^4)): independent of coopdyn's table and power form.
double chordLength(const QuinticSplineT<double, 2>& c, double u0, double u1, int n = 14) {
  const auto sum = [&](int pieces) {
    double total = 0.0;
    Eigen::Vector2d prev = c.eigenSpline()(u0);
    for (int i = 1; i <= pieces; ++i) {
      const Eigen::Vector2d next = c.eigenSpline()(u0 + (u1 - u0) * i / pieces);
      total += (next - prev).norm();
      prev = next;
    }
    return total;
  };
  const double a = sum(1 << n), b = sum(1 << (n + 1));
  return b + (b - a) / 3.0;
}

}  // namespace

TEST_CASE("the quintic spline's power form equals Eigen's B-spline evaluation", "[path]") {
  const Eigen::Matrix2Xd w = slalom();
  const SplinePath path(w);
  const QuinticSplineT<double, 2>& c = path.curve();
  const double range = c.back() - c.front();
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  double worst[5] = {0, 0, 0, 0, 0};
  for (int i = 0; i < 2000; ++i) {
    const double u = u01(rng);
    const Eigen::Matrix<double, 2, 5> eigen = c.eigenSpline().derivatives<4>(u);
    const SplineDerivativesT<double, 2> ours = c.evaluate(c.front() + u * range);
    for (int k = 0; k <= 4; ++k) {
      const double scale = std::pow(range, k);  // d/dp = (1/range) d/du
      worst[k] =
          std::max(worst[k], (ours.col(k) * scale - eigen.col(k)).norm() / (1.0 + eigen.col(k).norm()));
    }
  }
  for (int k = 0; k <= 4; ++k) CHECK(worst[k] < 1e-11);
  CHECK((c.firstDerivative(0.37 * range) - c.evaluate(0.37 * range).col(1)).norm() < 1e-14);
}

TEST_CASE("a path point equals the closed forms of Eigen's own spline derivatives", "[path]") {
  // Independent of the power form and of the reciprocal powers of sigma:
  // Eigen's B-spline derivatives at the same parameter, the curvature
  // kappa = (c' x c'') / |c'|^3 and its derivatives by the quotient rule, each power divided.
  const SplinePath path(slalom());
  const QuinticSplineT<double, 2>& c = path.curve();
  const double range = c.back() - c.front();
  const auto cross = [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a(0) * b(1) - a(1) * b(0);
  };
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  // Random arc lengths, and the spline's knots and their neighbours (the span is the table's).
  std::vector<double> at;
  for (int i = 0; i < 2000; ++i) at.push_back(path.length() * u01(rng));
  for (const double k : path.knotArcLengths())
    at.insert(at.end(), {k, std::nextafter(k, -1.0), std::nextafter(k, 1e9), k - 1e-9, k + 1e-9});
  double worst[6] = {0, 0, 0, 0, 0, 0};
  for (const double s : at) {
    const PathPoint point = path.evaluate(s);
    const Eigen::Matrix<double, 2, 5> e =
        c.eigenSpline().derivatives<4>((path.parameterAt(s) - c.front()) / range);
    const Eigen::Vector2d c1 = e.col(1) / range, c2 = e.col(2) / (range * range),
                          c3 = e.col(3) / std::pow(range, 3), c4 = e.col(4) / std::pow(range, 4);
    const double g = c1.norm(), g1 = c1.dot(c2) / g;                  // sigma, d sigma / dp
    const double g2 = (c2.squaredNorm() + c1.dot(c3) - g1 * g1) / g;  // d^2 sigma / dp^2
    const double X = cross(c1, c2), X1 = cross(c1, c3), X2 = cross(c2, c3) + cross(c1, c4);
    const double k0 = X / std::pow(g, 3);
    const double k1 = X1 / std::pow(g, 3) - 3.0 * X * g1 / std::pow(g, 4);
    const double k2 = X2 / std::pow(g, 3) - 6.0 * X1 * g1 / std::pow(g, 4) - 3.0 * X * g2 / std::pow(g, 4) +
                      12.0 * X * g1 * g1 / std::pow(g, 5);
    // d/ds = (1/sigma) d/dp.
    const double kappa_s = k1 / g, kappa_ss = (k2 / g - k1 * g1 / (g * g)) / g;
    const double theta = std::remainder(point.theta - std::atan2(c1(1), c1(0)), 2.0 * EIGEN_PI);
    const double scale = 1.0 + std::abs(k0) + std::abs(kappa_s) + std::abs(kappa_ss);
    worst[0] = std::max(worst[0], std::hypot(point.x - e(0, 0), point.y - e(1, 0)));
    worst[1] = std::max(worst[1], std::abs(theta));
    worst[2] = std::max(worst[2], std::abs(point.kappa - k0) / scale);
    worst[3] = std::max(worst[3], std::abs(point.kappa_s - kappa_s) / scale);
    worst[4] = std::max(worst[4], std::abs(point.kappa_ss - kappa_ss) / scale);
  }
  INFO("position " << worst[0] << ", theta " << worst[1] << ", kappa " << worst[2] << ", kappa_s " << worst[3]
                   << ", kappa_ss " << worst[4]);
  for (int k = 0; k < 5; ++k) CHECK(worst[k] < 1e-11);
}

TEST_CASE("theta is the tangent's atan2 to a few roundings, on gentle and on tight turns", "[path]") {
  // evaluate() takes theta as the interval's reference angle plus a short arctangent series of
  // the turn from it (atan2 beyond the series' range); std::atan2 of the same tangent, from the
  // power form at the same parameter, is the reference. The hairpin (waypoints 0.1 m apart on a
  // 0.3 m radius, half a turn) turns by 0.25 rad between its table's knots.
  Eigen::Matrix2Xd hairpin(2, 10);
  for (int k = 0; k < 10; ++k) {
    hairpin(0, k) = 0.3 * std::sin(EIGEN_PI * k / 9.0);
    hairpin(1, k) = -0.3 * std::cos(EIGEN_PI * k / 9.0);
  }
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  for (const Eigen::Matrix2Xd& w : {slalom(), hairpin}) {
    const SplinePath path(w);
    double worst = 0.0;
    for (int i = 0; i < 20000; ++i) {
      const double s = path.length() * (1.02 * u01(rng) - 0.01);  // a little beyond both ends too
      const PathPoint point = path.evaluate(s);
      const Eigen::Vector2d c1 = path.curve().evaluate(path.parameterAt(s)).col(1);
      const double error = std::remainder(point.theta - std::atan2(c1(1), c1(0)), 2.0 * EIGEN_PI);
      worst = std::max(worst, std::abs(error) / (1.0 + std::abs(point.theta)));
    }
    INFO(path.tableSize() << " knots, worst theta error " << worst << " (1 + |theta|)");
    CHECK(worst < 8 * std::numeric_limits<double>::epsilon());
  }
}

TEST_CASE("the path passes through every waypoint, at s = 0 and s = L at the ends", "[path]") {
  for (int n = 2; n <= 11; ++n) {
    const Eigen::Matrix2Xd w = slalom().leftCols(n);
    const SplinePath path(w);
    CHECK(path.waypointArcLength(0) == 0.0);
    CHECK(path.waypointArcLength(n - 1) == path.length());
    for (int k = 0; k < n; ++k) {
      // To the arc-length table's tolerance (p(s) is its Hermite interpolant).
      CHECK((path.position(path.waypointArcLength(k)) - w.col(k)).norm() <
            SplinePath::kArcLengthTolerance * path.length());
      if (k > 0) CHECK(path.waypointArcLength(k) > path.waypointArcLength(k - 1));
    }
  }
  // Two waypoints: the straight line, by arc length.
  Eigen::Matrix2Xd two(2, 2);
  two << 1.0, 4.0, 2.0, 6.0;
  const SplinePath line(two);
  CHECK(line.length() == Approx(5.0).epsilon(1e-14));
  const PathPoint mid = line.evaluate(2.5);
  CHECK(mid.x == Approx(2.5).epsilon(1e-14));
  CHECK(mid.y == Approx(4.0).epsilon(1e-14));
  CHECK(mid.theta == Approx(std::atan2(4.0, 3.0)).epsilon(1e-14));
  CHECK(std::abs(mid.kappa) < 1e-12);
}

TEST_CASE("the arc length is accurate to kArcLengthTolerance (chord sums of Eigen's spline)", "[path]") {
  const SplinePath path(slalom());
  const QuinticSplineT<double, 2>& c = path.curve();
  const double range = c.back() - c.front();
  double worst = 0.0;
  for (double s = 0.0; s <= path.length(); s += path.length() / 37.0) {
    const double u = (path.parameterAt(s) - c.front()) / range;
    worst = std::max(worst, std::abs(chordLength(c, 0.0, u) - s));
  }
  // Measured: 2.8e-12 m on this 11.1 m path, 2.5e-13 L (the chord sums' own error is below 1e-13 m).
  INFO("worst arc-length error " << worst << " m over L = " << path.length() << " m");
  CHECK(worst / path.length() < SplinePath::kArcLengthTolerance);
  // A negative control: the chord length of the waypoints is not the arc length.
  CHECK(std::abs(chordLength(c, 0.0, 1.0) - (c.back() - c.front())) > 1e-3);
}

TEST_CASE("theta, kappa, kappa' and kappa'' are the s-derivatives of position and of each other", "[path]") {
  const SplinePath path(slalom());
  const double h = 1e-4;
  double worst[4] = {0, 0, 0, 0};
  for (double s = 0.05; s < path.length() - 0.05; s += 0.0917) {
    const PathPoint a = path.evaluate(s - h), b = path.evaluate(s + h), m = path.evaluate(s);
    const Eigen::Vector2d tangent((b.x - a.x) / (2 * h), (b.y - a.y) / (2 * h));
    worst[0] = std::max(worst[0], (tangent - Eigen::Vector2d(std::cos(m.theta), std::sin(m.theta))).norm());
    worst[1] = std::max(worst[1], std::abs((b.theta - a.theta) / (2 * h) - m.kappa));
    worst[2] = std::max(worst[2], std::abs((b.kappa - a.kappa) / (2 * h) - m.kappa_s));
    worst[3] = std::max(worst[3], std::abs((b.kappa_s - a.kappa_s) / (2 * h) - m.kappa_ss));
  }
  // Central differences err by h^2/6 times the next derivative (kappa''' of this route is below 1e3 1/m^4).
  CHECK(worst[0] < 1e-7);
  CHECK(worst[1] < 1e-6);
  CHECK(worst[2] < 1e-5);
  CHECK(worst[3] < 1e-4);
}

TEST_CASE("the path is C4 across the spline's knots; its fifth derivative jumps there (negative control)",
          "[path]") {
  const SplinePath path(slalom());
  const std::vector<double>& knots = path.knotArcLengths();
  REQUIRE(knots.size() >= 4);
  const double d = 1e-7, h = 1e-3;
  double worstJump = 0.0, largestKink = 0.0;
  for (std::size_t i = 1; i + 1 < knots.size(); ++i) {
    const double sb = knots[i];
    const PathPoint l = path.evaluate(sb - d), r = path.evaluate(sb + d);
    // Value continuity of theta, kappa, kappa', kappa'': a jump would be O(1), a slope only O(d).
    worstJump = std::max({worstJump, std::abs(r.theta - l.theta), std::abs(r.kappa - l.kappa),
                          std::abs(r.kappa_s - l.kappa_s), std::abs(r.kappa_ss - l.kappa_ss)});
    // kappa''' (the fifth derivative of position) from one-sided differences on either side.
    const double left = (path.evaluate(sb - d).kappa_ss - path.evaluate(sb - h).kappa_ss) / (h - d);
    const double right = (path.evaluate(sb + h).kappa_ss - path.evaluate(sb + d).kappa_ss) / (h - d);
    largestKink = std::max(largestKink, std::abs(right - left));
  }
  INFO("largest jump of theta, kappa, kappa', kappa'' " << worstJump << ", of kappa''' " << largestKink);
  CHECK(worstJump < 1e-4);
  CHECK(largestKink > 1e-2);  // the check above would see a jump of that size
}

TEST_CASE("a circle sampled at spacing h: kappa converges to 1/R", "[path]") {
  const double R = 2.0;
  double previous = 1.0;
  for (const int n : {9, 17, 33, 65}) {
    Eigen::Matrix2Xd w(2, n);
    for (int k = 0; k < n; ++k) w.col(k) << R * std::cos(k * 3.0 / (n - 1)), R * std::sin(k * 3.0 / (n - 1));
    const SplinePath path(w);
    double worst = 0.0;
    // Away from the ends, whose curvature the spline's free end conditions set.
    for (double s = 0.25 * path.length(); s <= 0.75 * path.length(); s += 0.01) {
      const PathPoint pt = path.evaluate(s);
      worst = std::max({worst, std::abs(pt.kappa - 1.0 / R), std::abs(std::hypot(pt.x, pt.y) - R)});
    }
    INFO(n << " waypoints: worst |kappa - 1/R|, |r - R| " << worst);
    CHECK(worst < previous / 8.0);
    previous = worst;
  }
  CHECK(previous < 1e-6);
}

TEST_CASE("waypoint lists that make no path are refused, naming the waypoint", "[path]") {
  const auto index = [](const Eigen::Matrix2Xd& w) {
    try {
      const SplinePath path(w);
      return -2L;
    } catch (const WaypointError& e) {
      return e.index();
    }
  };
  CHECK(index(Eigen::Matrix2Xd(2, 0)) == -1);
  CHECK(index(slalom().leftCols(1)) == -1);
  Eigen::Matrix2Xd w = slalom();
  w.col(4) = w.col(3);
  CHECK(index(w) == 4);
  w = slalom();
  w(1, 6) = std::numeric_limits<double>::quiet_NaN();
  CHECK(index(w) == 6);
  w = slalom();
  w(0, 2) = std::numeric_limits<double>::infinity();
  CHECK(index(w) == 2);
  CHECK(index(slalom()) == -2);
  // A path that doubles back on itself through the same line has a cusp.
  Eigen::Matrix2Xd back(2, 3);
  back << 0.0, 1.0, 0.0, 0.0, 0.0, 0.0;
  CHECK_THROWS_AS(SplinePath(back), TrajectoryError);
}

TEST_CASE("the knot guide finds the binary search's knot for every x", "[path]") {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> gap(1e-6, 1.0);
  for (const int n : {1, 2, 3, 17, 500}) {
    std::vector<double> knots(1, -0.3);
    // Unevenly spaced knots: clusters of tiny gaps beside wide ones.
    for (int k = 1; k < n; ++k) knots.push_back(knots.back() + std::pow(gap(rng), 4));
    const KnotGuide<double> guide(knots, knots.size());
    std::vector<double> xs = {knots.front() - 1.0, knots.back() + 1.0, std::nan("")};
    for (const double k : knots) {
      xs.insert(xs.end(), {k, std::nextafter(k, -1e9), std::nextafter(k, 1e9)});
    }
    std::uniform_real_distribution<double> anywhere(knots.front() - 0.1, knots.back() + 0.1);
    for (int j = 0; j < 2000; ++j) xs.push_back(anywhere(rng));
    int mismatches = 0;
    for (const double x : xs) {
      if (guide.lastAtOrBelow(knots, x) != lastKnotAtOrBelow(knots, knots.size(), x)) ++mismatches;
    }
    INFO(n << " knots");
    CHECK(mismatches == 0);
  }
}
