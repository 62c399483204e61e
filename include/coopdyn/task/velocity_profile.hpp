#pragma once
/// @file velocity_profile.hpp
/// @brief C2 velocity profiles built from segments (docs/model.md, "The
/// paper's task"): the v(t) and omega(t) of the paper's Section 5.
///
/// A profile starts at an initial value and runs through segments. Each
/// segment moves the value from where the previous one left it to a target
/// over a duration T with the quintic smoothstep
///   S(s) = 10 s^3 - 15 s^4 + 6 s^5,  s = (t - t_k) / T in [0, 1],
/// value = a + (b - a) S(s). A segment whose target equals its start value is
/// a hold. Why the profile is C2 by construction: S(0) = 0 and S(1) = 1 make
/// the value continuous; S' and S'' vanish at s = 0 and s = 1, so the first
/// and second derivatives are zero on both sides of every junction (and
/// identically zero inside a hold). Before t = 0 the profile holds its
/// initial value, after the last segment its final value.
///
/// Within one segment the value is a polynomial of degree 5 in t, so its
/// integral (a degree-6 polynomial) is written in closed form: that gives the
/// heading theta(t) of M exactly (path.hpp).

#include <array>
#include <cmath>
#include <sstream>
#include <string>

#include "coopdyn/core/errors.hpp"
#include "coopdyn/core/scalar.hpp"
#include "coopdyn/task/knot_search.hpp"

namespace coopdyn {

/// The largest number of segments a profile holds (fixed-size storage, so
/// evaluation never allocates).
constexpr int kMaxProfileSegments = 32;

/// One segment: move to `target` over `duration` (s). Target in the unit of
/// the profile (m/s for v, rad/s for omega).
template <typename Scalar>
struct ProfileSegmentT {
  Scalar duration;  ///< T > 0 (s)
  Scalar target;    ///< value at the end of the segment
};

/// A profile's value and its first two time derivatives at one time.
template <typename Scalar>
struct ProfileSampleT {
  Scalar value;  ///< e.g. v (m/s) or omega (rad/s)
  Scalar rate;   ///< d value / dt
  Scalar accel;  ///< d^2 value / dt^2
};

/// The quintic smoothstep and its derivatives with respect to s, s in [0, 1]:
/// returns {S, S', S''}.
template <typename Scalar>
ProfileSampleT<Scalar> smoothstep(const Scalar& s) {
  const Scalar s2 = s * s;
  const Scalar s3 = s2 * s;
  ProfileSampleT<Scalar> out;
  out.value = s3 * (Scalar(10) + s * (Scalar(-15) + Scalar(6) * s));
  out.rate = Scalar(30) * s2 * (Scalar(1) + s * (Scalar(-2) + s));
  out.accel = Scalar(60) * s * (Scalar(1) + s * (Scalar(-3) + Scalar(2) * s));
  return out;
}

/// Integral of the smoothstep from 0 to s: 5/2 s^4 - 3 s^5 + s^6 (equals 1/2 at s = 1).
template <typename Scalar>
Scalar smoothstepIntegral(const Scalar& s) {
  const Scalar s2 = s * s;
  return s2 * s2 * (Scalar(2.5) + s * (Scalar(-3) + s));
}

/// A C2 profile: an initial value and up to kMaxProfileSegments segments.
/// Build with the constructor or add(), then call validate() once (it throws);
/// evaluate(), integral() never throw nor allocate.
template <typename Scalar>
class VelocityProfileT {
 public:
  /// A profile that holds `initial` for ever.
  explicit VelocityProfileT(const Scalar& initial = Scalar(0)) : initial_(initial) {}

  /// Appends "move to target over duration" (a hold if target equals the
  /// current final value). Throws TrajectoryError beyond kMaxProfileSegments
  /// segments, or for a non-positive or non-finite duration or target.
  VelocityProfileT& add(const Scalar& duration, const Scalar& target) {
    if (count_ >= kMaxProfileSegments) {
      throw TrajectoryError("profile: more than " + std::to_string(kMaxProfileSegments) + " segments");
    }
    const double T = scalarValue(duration), b = scalarValue(target);
    if (!std::isfinite(T) || !(T > 0.0)) fail("segment duration", T, "must be finite and > 0 s");
    if (!std::isfinite(b)) fail("segment target", b, "must be finite");
    segments_[count_] = {duration, target};
    start_[count_] = count_ == 0 ? Scalar(0) : start_[count_ - 1] + segments_[count_ - 1].duration;
    from_[count_] = finalValue();
    integral_[count_] =
        count_ == 0 ? Scalar(0) : integral_[count_ - 1] + segmentIntegral(count_ - 1, Scalar(1));
    ++count_;
    return *this;
  }

  /// Appends a hold of the current final value for `duration` (s).
  VelocityProfileT& hold(const Scalar& duration) { return add(duration, finalValue()); }

  /// Throws TrajectoryError if the initial value is not finite (segments are
  /// checked by add()).
  void validate() const {
    if (!std::isfinite(scalarValue(initial_))) fail("initial value", scalarValue(initial_), "must be finite");
  }

  /// The same profile in another scalar type (values pass through double).
  template <typename NewScalar>
  VelocityProfileT<NewScalar> cast() const {
    VelocityProfileT<NewScalar> out{NewScalar(scalarValue(initial_))};
    for (int k = 0; k < count_; ++k) {
      out.add(NewScalar(scalarValue(segments_[k].duration)), NewScalar(scalarValue(segments_[k].target)));
    }
    return out;
  }

  /// Number of segments.
  int size() const { return count_; }
  /// Segment k (0 <= k < size()).
  const ProfileSegmentT<Scalar>& segment(int k) const { return segments_[k]; }
  /// Start time of segment k (s).
  const Scalar& segmentStart(int k) const { return start_[k]; }
  /// The value before t = 0.
  const Scalar& initialValue() const { return initial_; }
  /// The value after the last segment.
  Scalar finalValue() const { return count_ == 0 ? initial_ : segments_[count_ - 1].target; }
  /// Sum of the segment durations (s).
  Scalar duration() const {
    return count_ == 0 ? Scalar(0) : start_[count_ - 1] + segments_[count_ - 1].duration;
  }

  /// Value, first and second time derivatives at time t (s). Exact: the
  /// chain rule on a + (b - a) S((t - t_k) / T).
  ProfileSampleT<Scalar> evaluate(const Scalar& t) const {
    const int k = find(t);
    if (k < 0) return {k == -1 ? initial_ : finalValue(), Scalar(0), Scalar(0)};
    const ProfileSegmentT<Scalar>& seg = segments_[k];
    const Scalar delta = seg.target - from_[k];
    const ProfileSampleT<Scalar> S = smoothstep(Scalar((t - start_[k]) / seg.duration));
    return {from_[k] + delta * S.value, delta * S.rate / seg.duration,
            delta * S.accel / (seg.duration * seg.duration)};
  }

  /// Closed-form integral of the value from 0 to t (unit of the value times
  /// s); t < 0 gives initial * t. Used for theta(t) = theta_0 + int omega.
  Scalar integral(const Scalar& t) const {
    if (count_ == 0 || t <= Scalar(0)) return initial_ * t;
    const int k = find(t);
    if (k == -2)
      return integral_[count_ - 1] + segmentIntegral(count_ - 1, Scalar(1)) + finalValue() * (t - duration());
    return integral_[k] + segmentIntegral(k, Scalar((t - start_[k]) / segments_[k].duration));
  }

 private:
  // Index of the segment containing t; -1 before the first, -2 after the last.
  int find(const Scalar& t) const {
    if (count_ == 0 || t < Scalar(0)) return -1;
    if (t >= duration()) return -2;
    return static_cast<int>(lastKnotAtOrBelow(start_, static_cast<std::size_t>(count_), t));
  }

  // Integral over segment k from its start to the fraction s of its duration.
  Scalar segmentIntegral(int k, const Scalar& s) const {
    const ProfileSegmentT<Scalar>& seg = segments_[k];
    return seg.duration * (from_[k] * s + (seg.target - from_[k]) * smoothstepIntegral(s));
  }

  [[noreturn]] static void fail(const char* what, double value, const char* problem) {
    std::ostringstream os;
    os.precision(17);
    os << "profile: " << what << " = " << value << " " << problem;
    throw TrajectoryError(os.str());
  }

  Scalar initial_;
  int count_ = 0;
  std::array<ProfileSegmentT<Scalar>, kMaxProfileSegments> segments_{};
  std::array<Scalar, kMaxProfileSegments> start_{};     // t_k
  std::array<Scalar, kMaxProfileSegments> from_{};      // value at t_k
  std::array<Scalar, kMaxProfileSegments> integral_{};  // integral from 0 to t_k
};

using ProfileSegment = ProfileSegmentT<double>;
using ProfileSample = ProfileSampleT<double>;
using VelocityProfile = VelocityProfileT<double>;

}  // namespace coopdyn
