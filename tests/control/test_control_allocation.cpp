// The regressor, the three controllers and the linearisation never touch the
// heap: Eigen's runtime malloc check is armed around every call.
//
// support/no_malloc.hpp makes the check work in every build type; this file
// is its own executable.
#include "support/no_malloc.hpp"

#include <catch2/catch.hpp>

#include "coopdyn/control/controllers.hpp"
#include "coopdyn/control/linearization.hpp"
#include "coopdyn/control/regressor.hpp"
#include "support/random_model.hpp"
#include "support/test_scalars.hpp"

using namespace coopdyn;

using coopdyn_test::NoMalloc;

TEMPLATE_TEST_CASE("controllers, regressor and linearisation do not allocate", "[allocation][control]",
                   COOPDYN_TEST_FLOATS) {
  using S = TestType;
  coopdyn_test::RandomModel rng(41);
  const ParametersT<S> p = rng.parameters().cast<S>();
  const ConfigurationT<S> q = rng.configuration().cast<S>();
  const WheelVectorT<S> u = rng.wheelSpeeds().cast<S>();
  const WheelVectorT<S> a = rng.wheelAccelerations().cast<S>();
  WheelReferenceT<S> ref;
  ref.qN = rng.vector4(-3.0, 3.0).cast<S>();
  ref.qN_dot = rng.wheelSpeeds().cast<S>();
  ref.qN_ddot = rng.wheelAccelerations().cast<S>();
  const WheelVectorT<S> gains = WheelVectorT<S>::Constant(S(10));
  const DynamicParametersT<S> gamma = DynamicParametersT<S>::Constant(S(0.1));
  const S width(0.05);
  // Construction validates and may build error strings; only evaluation is checked.
  const ComputedTorqueT<S> ct(p, gains, gains, width);
  const SlotineLiT<S> sl(p, gains, gains, width);
  const AdaptiveSlotineLiT<S> asl(p, gains, gains, gamma, width);
  const DynamicParametersT<S> theta = dynamicParameters(p);
  PlantStateT<S> x;
  x << q, u;
  S sum(0);
  {
    NoMalloc guard;
    sum += regressor(p, q, u, a, width).sum() + referenceRegressor(p, q, u, a, u, width).sum();
    sum += ct.torque(q, u, ref).sum() + sl.torque(q, u, ref).sum();
    const typename AdaptiveSlotineLiT<S>::Output out = asl.evaluate(q, u, ref, theta);
    sum += out.tau.sum() + out.thetaHatDot.sum() + asl.lyapunov(p, q, u, ref, theta);
    sum += mistunedParameters(p, S(0.2)).m0 + wheelAngles(q).sum();
    const LinearizationT<S> lin = linearizeDynamics(p, x, u, width);
    sum += lin.A.sum() + lin.B.sum() + lin.f.sum() + plantStateDerivative(p, x, u, width).sum();
  }
  CHECK(std::isfinite(static_cast<double>(sum)));
  CHECK(coopdyn_test::eigenAssertionFailures == 0);
}

TEST_CASE("the allocation check catches a heap allocation", "[allocation][control]") {
  CHECK(coopdyn_test::allocationIsCaught());
}
