#pragma once
/// @file parameters.hpp
/// @brief Physical parameters of the formation, in the paper's symbols.

#include <cmath>
#include <sstream>
#include <string>

#include "coopdyn/core/errors.hpp"
#include "coopdyn/core/scalar.hpp"
#include "coopdyn/core/types.hpp"

namespace coopdyn {

/// Standard gravity (m/s^2), used to derive the static wheel loads N_ij.
constexpr double kStandardGravity = 9.80665;

/// Physical parameters (SI units). Names follow eq. 3.8 and eq. 3.3 of the
/// paper; docs/model.md, "Kinetic energy" and "Geometry", fixes their meaning.
///
/// Wheel-indexed vectors (f, N) are ordered as q_N: [11, 21, 12, 22]
/// (wheel i of robot j; wheel 1 is the right one).
template <typename Scalar>
struct ParametersT {
  Scalar m0;    ///< beam mass (kg)
  Scalar m1;    ///< robot frame mass (kg)
  Scalar m11;   ///< drive-wheel mass (kg)
  Scalar I0z;   ///< beam inertia about the vertical through M (kg m^2)
  Scalar Iz1;   ///< frame inertia about its vertical mass-centre axis (kg m^2)
  Scalar Iz11;  ///< wheel inertia about its axle (kg m^2)
  Scalar Ix11;  ///< wheel inertia about a (vertical) diameter (kg m^2)
  Scalar r;     ///< wheel radius (m)
  Scalar l;     ///< distance A_1 A_2 between the beam's attachment points (m)
  Scalar l1;    ///< half the track of a robot (m)
  Scalar l2;    ///< frame mass centre behind the axle, either sign (m)
  WheelVectorT<Scalar> f;  ///< rolling-resistance lever arms f_ij (m)
  WheelVectorT<Scalar> N;  ///< normal loads N_ij on the drive wheels (N)
  /// The slot model only (robot 2's pin slides in a slot along the beam):
  /// the stiffness (N/m) and damping (N s/m) of the spring and damper along
  /// the slot, rest length l; 0 and 0 make a free slot. The paper's model
  /// and the pinned beam have no slot and do not read them.
  Scalar slot_stiffness = Scalar(0);
  Scalar slot_damping = Scalar(0);

  /// The documented default set of docs/model.md ("The paper's task"):
  /// a small laboratory robot of about 10 kg carrying a 10 kg, 1.5 m beam.
  /// N_ij is the static load, see staticWheelLoad().
  static ParametersT defaults() {
    ParametersT p;
    p.m0 = Scalar(10.0);
    p.l = Scalar(1.5);
    p.I0z = p.m0 * p.l * p.l / Scalar(12);
    p.m1 = Scalar(9.0);
    p.Iz1 = Scalar(0.23);
    p.m11 = Scalar(0.5);
    p.r = Scalar(0.0825);
    p.Iz11 = p.m11 * p.r * p.r / Scalar(2);
    p.Ix11 = p.m11 * p.r * p.r / Scalar(4);
    p.l1 = Scalar(0.165);
    p.l2 = Scalar(0.05);
    p.f.setConstant(Scalar(0.001));
    p.setStaticWheelLoads();
    return p;
  }

  /// Static load on each drive wheel (N): each robot carries half the beam,
  /// its frame and its two wheels, shared by its two drive wheels (casters
  /// neglected, as in the paper): g (m0/2 + m1 + 2 m11) / 2.
  Scalar staticWheelLoad(Scalar g = Scalar(kStandardGravity)) const {
    return g * (m0 / Scalar(2) + m1 + Scalar(2) * m11) / Scalar(2);
  }

  /// Sets every N_ij to staticWheelLoad(g); call after changing a mass.
  ParametersT& setStaticWheelLoads(Scalar g = Scalar(kStandardGravity)) {
    N.setConstant(staticWheelLoad(g));
    return *this;
  }

  /// The same parameters in another scalar type (e.g. an autodiff scalar).
  template <typename NewScalar>
  ParametersT<NewScalar> cast() const {
    ParametersT<NewScalar> p;
    p.m0 = NewScalar(m0);
    p.m1 = NewScalar(m1);
    p.m11 = NewScalar(m11);
    p.I0z = NewScalar(I0z);
    p.Iz1 = NewScalar(Iz1);
    p.Iz11 = NewScalar(Iz11);
    p.Ix11 = NewScalar(Ix11);
    p.r = NewScalar(r);
    p.l = NewScalar(l);
    p.l1 = NewScalar(l1);
    p.l2 = NewScalar(l2);
    for (int i = 0; i < kNumWheels; ++i) {
      p.f(i) = NewScalar(f(i));
      p.N(i) = NewScalar(N(i));
    }
    p.slot_stiffness = NewScalar(slot_stiffness);
    p.slot_damping = NewScalar(slot_damping);
    return p;
  }

#if COOPDYN_HAS_EXCEPTIONS
  /// Throws ParameterError naming the first non-physical field, its value
  /// and its range: NaN or Inf anywhere, a value outside its physical range,
  /// a zero total mass, or an Iz11 too small for M_N to be well conditioned.
  /// Always on (also in release builds).
  ///
  /// The ranges (SI units) span every wheeled robot and beam the model is
  /// meant for, from a toy to an industrial carrier, and keep every product
  /// of the model (m r^2 / l1^2, g m, ...) far from overflow and underflow,
  /// so that what validate() accepts, the model computes:
  ///   m0, m1, m11          [0, 1e4] kg
  ///   I0z, Iz1, Ix11       [0, 1e10] kg m^2
  ///   Iz11                 [1e-9, 1e10] kg m^2, and at least 1e-8 of the
  ///                        wheel-speed inertia scale r^2 (m0 + 2 m1 + 4 m11
  ///                        + (I0z + 2 Iz1 + 4 Ix11) / l1^2) (below)
  ///   r                    [1e-3, 10] m
  ///   l                    [1e-2, 1e3] m
  ///   l1                   [1e-3, 10] m
  ///   l2                   [-10, 10] m
  ///   f_ij                 [0, 1] m
  ///   N_ij                 [0, 1e7] N
  ///   slot_stiffness       [0, 1e9] N/m (a steel bar of 1 cm^2 and 1 m is 2e7 N/m)
  ///   slot_damping         [0, 1e7] N s/m
  ///
  /// Iz11 > 0 is required because it alone gives inertia to the motion in
  /// which the two robots' wheel speeds cancel in M's velocity (the model sets
  /// v_M to the mean of the robots' velocities); with it, M_N is positive
  /// definite for every q (docs/model.md). Its relative bound compares it
  /// with the largest inertia a wheel speed sees (a bound of M_N's entries),
  /// so that M_N is not dominated by rounding in the direction only Iz11
  /// gives inertia to (without the bound, Iz11 = 5e-324 passes and gives a
  /// non-positive-definite M_N); the factor 1e-8 is a margin, not a measured
  /// condition number.
  void validate() const {
    const auto check = [](const char* name, const Scalar& value, double lo, double hi, const char* unit) {
      const double v = scalarValue(value);
      if (!std::isfinite(v)) fail(name, v, "must be finite");
      if (!(v >= lo && v <= hi)) {
        std::ostringstream os;
        os << "is outside the physical range [" << lo << ", " << hi << "] " << unit;
        fail(name, v, os.str().c_str());
      }
    };
    check("m0", m0, 0.0, 1e4, "kg");
    check("m1", m1, 0.0, 1e4, "kg");
    check("m11", m11, 0.0, 1e4, "kg");
    check("I0z", I0z, 0.0, 1e10, "kg m^2");
    check("Iz1", Iz1, 0.0, 1e10, "kg m^2");
    check("Iz11", Iz11, 1e-9, 1e10, "kg m^2");
    check("Ix11", Ix11, 0.0, 1e10, "kg m^2");
    check("r", r, 1e-3, 10.0, "m");
    check("l", l, 1e-2, 1e3, "m");
    check("l1", l1, 1e-3, 10.0, "m");
    check("l2", l2, -10.0, 10.0, "m");
    static const char* const kF[] = {"f_11", "f_21", "f_12", "f_22"};
    static const char* const kN[] = {"N_11", "N_21", "N_12", "N_22"};
    for (int i = 0; i < kNumWheels; ++i) {
      check(kF[i], f(i), 0.0, 1.0, "m");
      check(kN[i], N(i), 0.0, 1e7, "N");
    }
    check("slot_stiffness", slot_stiffness, 0.0, 1e9, "N/m");
    check("slot_damping", slot_damping, 0.0, 1e7, "N s/m");
    const double total = scalarValue(m0) + 2.0 * scalarValue(m1) + 4.0 * scalarValue(m11);
    if (!(total > 0.0)) fail("m0 + 2 m1 + 4 m11", total, "total mass must be > 0");
    const double rr = scalarValue(r) * scalarValue(r), l1l1 = scalarValue(l1) * scalarValue(l1);
    const double scale =
        rr * (total + (scalarValue(I0z) + 2.0 * scalarValue(Iz1) + 4.0 * scalarValue(Ix11)) / l1l1);
    if (!(scalarValue(Iz11) >= 1e-8 * scale)) {
      std::ostringstream os;
      os.precision(6);
      os << "is below 1e-8 of the wheel-speed inertia scale "
         << "r^2 (m0 + 2 m1 + 4 m11 + (I0z + 2 Iz1 + 4 Ix11) / l1^2) = " << scale
         << " kg m^2: M_N would be too ill-conditioned to solve";
      fail("Iz11", scalarValue(Iz11), os.str().c_str());
    }
  }

 private:
  [[noreturn]] static void fail(const char* name, double value, const char* problem) {
    std::ostringstream os;
    os.precision(17);
    os << "= " << value << " " << problem;
    throw ParameterError(name, os.str());
  }
#endif  // COOPDYN_HAS_EXCEPTIONS: without exceptions there is no validate()
};

using Parameters = ParametersT<double>;
using ParametersF = ParametersT<float>;

}  // namespace coopdyn
