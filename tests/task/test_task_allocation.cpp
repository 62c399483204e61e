// Evaluating the task (kinematics, torques, lambda, energy) never touches the
// heap once the trajectory is built (support/no_malloc.hpp; own executable).
#include "support/no_malloc.hpp"

#include <catch2/catch.hpp>
#include <cmath>

#include "coopdyn/task/task.hpp"

using namespace coopdyn;

TEST_CASE("evaluating the task allocates nothing", "[allocation][task]") {
  const Trajectory tr(Parameters::defaults(), Task::defaultTask());
  double sum = 0;
  {
    coopdyn_test::NoMalloc guard;
    for (double t = 0.0; t <= 20.0; t += 0.5) {
      const TrajectoryPoint pt = tr.evaluate(t);
      sum += pt.tau.sum() + pt.lambda.sum() + pt.energy + tr.torques(t).sum();
    }
  }
  CHECK(std::isfinite(sum));
  CHECK(coopdyn_test::eigenAssertionFailures == 0);
}

TEST_CASE("the task's allocation check catches a heap allocation", "[allocation][task]") {
  CHECK(coopdyn_test::allocationIsCaught());
}
