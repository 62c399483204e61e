#pragma once
/// @file sin_cos.hpp
/// @brief sin and cos of one angle together: sinCos(x, s, c).
///
/// For double, a table and a short polynomial instead of the C library's
/// sin and cos: x = n h + r with h = 2 pi/128 and |r| <= h/2 (Cody-Waite
/// reduction with h split in three parts, exact for |n| < 2^20), then
/// sin x = S_n cos r + C_n sin r and cos x = C_n cos r - S_n sin r with S_n,
/// C_n from a table of sin(2 pi k/128) rounded to nearest, and sin r, cos r
/// by their Taylor series to r^7 and r^8 (the first omitted terms are below
/// 1e-20 for |r| <= pi/128), evaluated by Estrin's scheme. Beyond |x| = 4.9e4 rad, and for a NaN or an
/// infinity, it calls std::sin and std::cos. tests/core/test_sin_cos.cpp
/// bounds the difference to std::sin and std::cos (absolute, 2 ulp of 1).
/// Every other scalar (float, Eigen's AutoDiffScalar) uses sin and cos found
/// by argument-dependent lookup.

#include <Eigen/Core>
#include <cmath>
#include <cstdint>

#include "coopdyn/core/inline.hpp"

namespace coopdyn {

namespace detail {

/// sin(2 pi k / 128), k = 0..127, each rounded to the nearest double.
// clang-format off
alignas(64) inline constexpr double kSinTable[128] = {
    0.0, 0.049067674327418015, 0.0980171403295606, 0.14673047445536175,
    0.19509032201612828, 0.2429801799032639, 0.2902846772544624, 0.33688985339222005,
    0.3826834323650898, 0.4275550934302821, 0.47139673682599764, 0.5141027441932218,
    0.5555702330196022, 0.5956993044924334, 0.6343932841636455, 0.6715589548470184,
    0.7071067811865476, 0.7409511253549591, 0.773010453362737, 0.8032075314806449,
    0.8314696123025452, 0.8577286100002721, 0.881921264348355, 0.9039892931234433,
    0.9238795325112867, 0.9415440651830208, 0.9569403357322088, 0.970031253194544,
    0.9807852804032304, 0.989176509964781, 0.9951847266721969, 0.9987954562051724,
    1.0, 0.9987954562051724, 0.9951847266721969, 0.989176509964781,
    0.9807852804032304, 0.970031253194544, 0.9569403357322088, 0.9415440651830208,
    0.9238795325112867, 0.9039892931234433, 0.881921264348355, 0.8577286100002721,
    0.8314696123025452, 0.8032075314806449, 0.773010453362737, 0.7409511253549591,
    0.7071067811865476, 0.6715589548470184, 0.6343932841636455, 0.5956993044924334,
    0.5555702330196022, 0.5141027441932218, 0.47139673682599764, 0.4275550934302821,
    0.3826834323650898, 0.33688985339222005, 0.2902846772544624, 0.2429801799032639,
    0.19509032201612828, 0.14673047445536175, 0.0980171403295606, 0.049067674327418015,
    1.1419936994248699e-61, -0.049067674327418015, -0.0980171403295606, -0.14673047445536175,
    -0.19509032201612828, -0.2429801799032639, -0.2902846772544624, -0.33688985339222005,
    -0.3826834323650898, -0.4275550934302821, -0.47139673682599764, -0.5141027441932218,
    -0.5555702330196022, -0.5956993044924334, -0.6343932841636455, -0.6715589548470184,
    -0.7071067811865476, -0.7409511253549591, -0.773010453362737, -0.8032075314806449,
    -0.8314696123025452, -0.8577286100002721, -0.881921264348355, -0.9039892931234433,
    -0.9238795325112867, -0.9415440651830208, -0.9569403357322088, -0.970031253194544,
    -0.9807852804032304, -0.989176509964781, -0.9951847266721969, -0.9987954562051724,
    -1.0, -0.9987954562051724, -0.9951847266721969, -0.989176509964781,
    -0.9807852804032304, -0.970031253194544, -0.9569403357322088, -0.9415440651830208,
    -0.9238795325112867, -0.9039892931234433, -0.881921264348355, -0.8577286100002721,
    -0.8314696123025452, -0.8032075314806449, -0.773010453362737, -0.7409511253549591,
    -0.7071067811865476, -0.6715589548470184, -0.6343932841636455, -0.5956993044924334,
    -0.5555702330196022, -0.5141027441932218, -0.47139673682599764, -0.4275550934302821,
    -0.3826834323650898, -0.33688985339222005, -0.2902846772544624, -0.2429801799032639,
    -0.19509032201612828, -0.14673047445536175, -0.0980171403295606, -0.049067674327418015,
};
// clang-format on

constexpr double kInverseStep = 20.371832715762604;  // 128 / (2 pi)
// The step 2 pi/128 as P1 + P2 + P3: P1 and P2 carry 32 significant bits, so
// n P1 and n P2 are exact for |n| < 2^21.
constexpr double kP1 = 0.049087385210441425;
constexpr double kP2 = 1.8990939082199894e-12;
constexpr double kP3 = 6.319582027487346e-23;
constexpr double kLimit = 4.9e4;               // |n| <= 1e6 < 2^20
constexpr double kRound = 6755399441055744.0;  // 1.5 * 2^52: adding it rounds to an integer

// sin and cos of x = n h + r from the table entries of n and the series of r,
// for double or for Eigen::Array2d (two angles in one vector register). The
// series are evaluated by Estrin's scheme (powers z, z^2 side by side) rather
// than Horner's: the same terms, but about half the dependent multiply-adds,
// which is what a single evaluation waits for.
template <typename T>
COOPDYN_INLINE void sinCosReduced(const T& r, const T& sn, const T& cn, T& s, T& c) noexcept {
  const T z = r * r;
  const T z2 = z * z;
  // sin r = r + r z (-1/6 + z/120 - z^2/5040); cos r = 1 + cm,
  // cm = -z/2 + z^2/24 + z^2 (-z/720 + z^2/40320).
  const T sp = (-1.0 / 6.0 + z * (1.0 / 120.0)) + z2 * (-1.0 / 5040.0);
  const T sr = r + (r * z) * sp;
  const T cm = (z * -0.5 + z2 * (1.0 / 24.0)) + z2 * (z * (-1.0 / 720.0) + z2 * (1.0 / 40320.0));
  s = sn + (sn * cm + cn * sr);
  c = cn + (cn * cm - sn * sr);
}

// The reduced angle r = x - n h, with h = P1 + P2 + P3: x - n P1 is exact, and
// n P2 + n P3 (below 2e-6 for |n| <= 1e6) is formed beside it, so r waits for
// two subtractions after n P1, not three.
template <typename T>
COOPDYN_INLINE T reducedAngle(const T& x, const T& n) noexcept {
  return (x - n * kP1) - (n * kP2 + n * kP3);
}

}  // namespace detail

/// s = sin(x), c = cos(x) for any scalar with sin and cos (ADL).
template <typename Scalar>
inline void sinCos(const Scalar& x, Scalar& s, Scalar& c) {
  using std::cos;
  using std::sin;
  s = sin(x);
  c = cos(x);
}

/// std::sin and std::cos of x: the fallback beyond the table's range (and
/// for NaN and infinities), kept out of line so that the fast path inlines.
EIGEN_DONT_INLINE inline void sinCosLibrary(double x, double& s, double& c) noexcept {
  s = std::sin(x);
  c = std::cos(x);
}

/// s = sin(x), c = cos(x) for double, by the table of this header.
/// Allocation-free, no branch on the angle's value below |x| = 4.9e4 rad.
/// Always inlined: as a call, its results would go through memory.
COOPDYN_INLINE void sinCos(const double& x, double& s, double& c) noexcept {
  using namespace detail;
  if (EIGEN_PREDICT_FALSE(!(std::abs(x) <= kLimit))) {
    sinCosLibrary(x, s, c);
    return;
  }
  const double n = (x * kInverseStep + kRound) - kRound;
  const double r = reducedAngle(x, n);
  const unsigned k = static_cast<unsigned>(static_cast<std::int32_t>(n));
  // cos(a) = sin(a + pi/2): the entry 32 steps on.
  sinCosReduced(r, kSinTable[k & 127u], kSinTable[(k + 32u) & 127u], s, c);
}

/// sin and cos of two angles at once: (s0, c0) of x0 and (s1, c1) of x1, the
/// same values as two sinCos() calls, with the arithmetic of both in one
/// Eigen::Array2d (one vector register where Eigen vectorises).
template <typename Scalar>
inline void sinCos2(const Scalar& x0, const Scalar& x1, Scalar& s0, Scalar& c0, Scalar& s1, Scalar& c1) {
  sinCos(x0, s0, c0);
  sinCos(x1, s1, c1);
}

/// Two sinCos() calls, out of line: sinCos2()'s path when an angle is
/// beyond the table's range, kept out of the inlined fast path.
EIGEN_DONT_INLINE inline void sinCos2Separately(double x0, double x1, double& s0, double& c0, double& s1,
                                                double& c1) noexcept {
  sinCos(x0, s0, c0);
  sinCos(x1, s1, c1);
}

/// sinCos2() for double, always inlined as sinCos() is.
COOPDYN_INLINE void sinCos2(const double& x0, const double& x1, double& s0, double& c0, double& s1,
                            double& c1) noexcept {
  using namespace detail;
  if (EIGEN_PREDICT_FALSE(!(std::abs(x0) <= kLimit && std::abs(x1) <= kLimit))) {
    sinCos2Separately(x0, x1, s0, c0, s1, c1);
    return;
  }
  const Eigen::Array2d x(x0, x1);
  const Eigen::Array2d n = (x * kInverseStep + kRound) - kRound;
  const Eigen::Array2d r = reducedAngle(x, n);
  const unsigned k0 = static_cast<unsigned>(static_cast<std::int32_t>(n(0)));
  const unsigned k1 = static_cast<unsigned>(static_cast<std::int32_t>(n(1)));
  const Eigen::Array2d sn(kSinTable[k0 & 127u], kSinTable[k1 & 127u]);
  const Eigen::Array2d cn(kSinTable[(k0 + 32u) & 127u], kSinTable[(k1 + 32u) & 127u]);
  Eigen::Array2d s, c;
  sinCosReduced(r, sn, cn, s, c);
  s0 = s(0);
  c0 = c(0);
  s1 = s(1);
  c1 = c(1);
}

}  // namespace coopdyn
