// The old flat include paths (before include/coopdyn/ was grouped by layer)
// still compile and name the same entities: code written against them keeps
// building.
#include <catch2/catch.hpp>
#include <type_traits>

#include "coopdyn/types.hpp"
#include "coopdyn/scalar.hpp"
#include "coopdyn/errors.hpp"
#include "coopdyn/parameters.hpp"
#include "coopdyn/robot_velocities.hpp"
#include "coopdyn/rolling_resistance.hpp"
#include "coopdyn/generalized_dynamics.hpp"
#include "coopdyn/kinematics.hpp"
#include "coopdyn/projected_dynamics.hpp"
#include "coopdyn/inverse_dynamics.hpp"
#include "coopdyn/forward_dynamics.hpp"
#include "coopdyn/constraint_forces.hpp"
#include "coopdyn/energy.hpp"
#include "coopdyn/reference_dynamics.hpp"
#include "coopdyn/paper/reference_dynamics.hpp"
#include "coopdyn/velocity_profile.hpp"
#include "coopdyn/path.hpp"
#include "coopdyn/formation_kinematics.hpp"
#include "coopdyn/task.hpp"
#include "coopdyn/regressor.hpp"
#include "coopdyn/controllers.hpp"
#include "coopdyn/linearization.hpp"

TEST_CASE("the old flat include paths still name the library's entities", "[core][layers]") {
  STATIC_REQUIRE(std::is_same<coopdyn::Parameters, coopdyn::ParametersT<double>>::value);
  const coopdyn::Parameters p = coopdyn::Parameters::defaults();
  const coopdyn::Configuration q = coopdyn::Configuration::Zero();
  const coopdyn::WheelVector zero = coopdyn::WheelVector::Zero();
  // At rest with no acceleration the torques are the rolling resistance only,
  // which vanishes at zero wheel speed.
  const coopdyn::WheelVector tau = coopdyn::inverseDynamics(p, q, zero, zero);
  CHECK(tau.isZero(0.0));
}

TEST_CASE("the generic products keep their former namespace name coopdyn::reference", "[core][layers]") {
  const coopdyn::Parameters p = coopdyn::Parameters::defaults();
  coopdyn::Configuration q = coopdyn::Configuration::Zero();
  q(coopdyn::kBeta1) = 0.3;
  const coopdyn::WheelMatrix viaGeneric = coopdyn::generic::projectedMassMatrix(p, q);
  const coopdyn::WheelMatrix viaOldName = coopdyn::reference::projectedMassMatrix(p, q);
  CHECK(viaGeneric == viaOldName);
  CHECK(viaGeneric(0, 0) > 0.0);
}
