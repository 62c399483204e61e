#pragma once
// Tasks shared by the test suites beside Task::defaultTask().

#include "coopdyn/coopdyn.hpp"

namespace coopdyn_test {

/// The default task with another formation.
inline coopdyn::Task taskWith(coopdyn::Formation formation) {
  coopdyn::Task task = coopdyn::Task::defaultTask();
  task.formation = formation;
  return task;
}

/// An abreast task of 20 s that speeds up, reverses and turns both ways (the
/// beam perpendicular to M's path throughout: the pinned beam's perpendicular set).
inline coopdyn::Task abreastTask() {
  coopdyn::Task task = coopdyn::Task::defaultTask();
  task.formation = coopdyn::Formation::kAbreast;
  task.v = coopdyn::VelocityProfile(0.0);
  task.v.add(3.0, 0.5).hold(5.0).add(3.0, 0.0).hold(2.0).add(3.0, -0.2).add(4.0, 0.0);
  task.omega = coopdyn::VelocityProfile(0.0);
  task.omega.hold(2.0).add(3.0, 0.5).add(4.0, -0.3).add(2.0, 0.0).add(2.0, 0.6).add(3.0, 0.0).hold(4.0);
  task.duration = 20.0;
  return task;
}

}  // namespace coopdyn_test
