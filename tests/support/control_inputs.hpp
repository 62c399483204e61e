#pragma once
// What the controller and linearization tests hand a model besides its state:
// evaluation options with a rolling-resistance width, and a random reference.

#include "coopdyn/control/controllers.hpp"
#include "coopdyn/core/model_base.hpp"
#include "support/random_model.hpp"

namespace coopdyn_test {

/// Model's evaluation options with the sign's smoothing width (0: the exact sign).
template <typename Model>
typename coopdyn::ModelTraits<Model>::Options widthOptions(double width) {
  typename coopdyn::ModelTraits<Model>::Options o;
  o.resistance_width = width;
  return o;
}

/// A reference q_N, q_N_dot, q_N_ddot in the ranges of RandomModel's states.
inline coopdyn::WheelReference randomReference(RandomModel& rng) {
  coopdyn::WheelReference ref;
  ref.qN = rng.vector4(-M_PI, M_PI);
  ref.qN_dot = rng.wheelSpeeds();
  ref.qN_ddot = rng.wheelAccelerations();
  return ref;
}

}  // namespace coopdyn_test
