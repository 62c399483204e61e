// The paper's task: velocity profiles, Task, and Trajectory evaluated at an
// array of times into named arrays.

#include <nanobind/nanobind.h>
#include <nanobind/ndarray.h>
#include <nanobind/stl/pair.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/vector.h>

#include <utility>
#include <vector>

#include "arrays.hpp"
#include "bindings.hpp"
#include "coopdyn/task.hpp"

namespace coopdyn::python {

namespace nb = nanobind;

namespace {

/// A time array: a 0-d or 1-d array of times (s).
Batch timeBatch(const In& t, const char* name) {
  if (t.ndim() == 0) return Batch{1, true};
  if (t.ndim() == 1) return Batch{t.shape(0), false};
  throw nb::value_error(
      (std::string(name) + ": expected a float or shape (n,), got " + shapeString(t)).c_str());
}

nb::object scalarOr(const Batch& b, Output<double>& out) {
  if (b.single) return nb::float_(out.data[0]);
  return nb::cast(out.array);
}

/// Trajectory::evaluate() at each time, one array per quantity.
struct TrajectoryArrays {
  Out t, x, y, theta, v, omega, q, q_dot, qN_dot, qN_ddot, nu, nu_dot, delta, tau, constraint_forces, energy,
      power, rigid_beam;
};

}  // namespace

void bindTask(nb::module_& m) {
  nb::enum_<Formation>(m, "Formation", "The two formations of the paper's task.")
      .value("TANDEM", Formation::kTandem, "beam tangent to M's path, robot 1 in front")
      .value("ABREAST", Formation::kAbreast, "beam perpendicular to M's path, robot 1 on the left");

  nb::class_<VelocityProfile>(m, "VelocityProfile",
                              "A C2 velocity profile (task/velocity_profile.hpp): an initial value and up to "
                              "32 segments, each a quintic smoothstep to its target over its duration.")
      .def(nb::init<double>(), nb::arg("initial") = 0.0, "A profile that holds `initial` for ever.")
      .def("add", &VelocityProfile::add, nb::arg("duration"), nb::arg("target"), nb::rv_policy::reference,
           "Appends 'move to target over duration (s)'; returns self. TrajectoryError for a "
           "non-positive or non-finite duration, a non-finite target, or more than 32 segments.")
      .def("hold", &VelocityProfile::hold, nb::arg("duration"), nb::rv_policy::reference,
           "Appends a hold of the current final value for duration (s); returns self.")
      .def("validate", &VelocityProfile::validate)
      .def_prop_ro("initial_value", &VelocityProfile::initialValue)
      .def_prop_ro("final_value", &VelocityProfile::finalValue)
      .def_prop_ro("duration", &VelocityProfile::duration, "sum of the segment durations (s)")
      .def_prop_ro(
          "segments",
          [](const VelocityProfile& p) {
            std::vector<std::pair<double, double>> out;
            for (int k = 0; k < p.size(); ++k) out.emplace_back(p.segment(k).duration, p.segment(k).target);
            return out;
          },
          "the segments as (duration, target) pairs")
      .def(
          "evaluate",
          [](const VelocityProfile& p, const ArrayLike& t) {
            const Batch b = timeBatch(t, "t");
            Output<double> value(b, {}), rate(b, {}), accel(b, {});
            forEach(b, [&](std::size_t i) {
              const ProfileSample s = p.evaluate(t.data()[i]);
              value.data[i] = s.value;
              rate.data[i] = s.rate;
              accel.data[i] = s.accel;
            });
            return nb::make_tuple(scalarOr(b, value), scalarOr(b, rate), scalarOr(b, accel));
          },
          nb::arg("t"), "(value, rate, accel) at times t (a float or (n,), s).");

  nb::class_<Task>(m, "Task",
                   "What the formation is asked to do (Section 5; docs/model.md, 'The paper's task'): M's "
                   "speed v (m/s) and turn rate omega (rad/s) as profiles, the formation, the start pose "
                   "and the duration (s).")
      .def(
          "__init__",
          [](Task* self, const VelocityProfile& v, const VelocityProfile& omega, Formation formation,
             double x0, double y0, double theta0, double duration) {
            Task* t = new (self) Task();
            t->v = v;
            t->omega = omega;
            t->formation = formation;
            t->x0 = x0;
            t->y0 = y0;
            t->theta0 = theta0;
            t->duration = duration;
          },
          nb::kw_only(), nb::arg("v"), nb::arg("omega"), nb::arg("formation") = Formation::kTandem,
          nb::arg("x0") = 0.0, nb::arg("y0") = 0.0, nb::arg("theta0") = 0.0, nb::arg("duration"))
      .def_static("default", &Task::defaultTask,
                  "The embedded default task of docs/model.md: 20 s in tandem; M speeds up from rest to "
                  "0.4 m/s, turns left by 90 degrees, then right by 90 degrees, and comes to rest.")
      .def_rw("v", &Task::v, "M's speed along its path (m/s)")
      .def_rw("omega", &Task::omega, "M's path turn rate theta_dot (rad/s)")
      .def_rw("formation", &Task::formation)
      .def_rw("x0", &Task::x0, "x_M(0) (m)")
      .def_rw("y0", &Task::y0, "y_M(0) (m)")
      .def_rw("theta0", &Task::theta0, "theta(0), M's path heading (rad)")
      .def_rw("duration", &Task::duration, "length of the run (s)")
      .def("validate", &Task::validate,
           "TrajectoryError for a non-finite start pose or profile, or a bad duration.");

  nb::class_<TrajectoryArrays>(m, "TrajectorySamples",
                               "Trajectory.evaluate() at n times: one array per quantity, leading axis n.")
      .def_ro("t", &TrajectoryArrays::t, "time (n,) (s)")
      .def_ro("x", &TrajectoryArrays::x, "x_M of the path (n,) (m)")
      .def_ro("y", &TrajectoryArrays::y, "y_M of the path (n,) (m)")
      .def_ro("theta", &TrajectoryArrays::theta, "path heading theta (n,) (rad)")
      .def_ro("v", &TrajectoryArrays::v, "M's speed, its rate and its second rate (n, 3)")
      .def_ro("omega", &TrajectoryArrays::omega, "M's turn rate, its rate and its second rate (n, 3)")
      .def_ro("q", &TrajectoryArrays::q, "generalised coordinates (n, 9) (m, rad)")
      .def_ro("q_dot", &TrajectoryArrays::q_dot, "D q_N_dot (n, 9), eq. 2.3")
      .def_ro("qN_dot", &TrajectoryArrays::qN_dot, "wheel speeds (n, 4) (rad/s)")
      .def_ro("qN_ddot", &TrajectoryArrays::qN_ddot, "wheel accelerations (n, 4) (rad/s^2)")
      .def_ro("nu", &TrajectoryArrays::nu, "robot velocities [v_1, beta_1_dot, v_2, beta_2_dot] (n, 4)")
      .def_ro("nu_dot", &TrajectoryArrays::nu_dot, "their rates (n, 4)")
      .def_ro("delta", &TrajectoryArrays::delta,
              "steering delta = beta_1 - phi (tandem; 0 abreast) (n,) (rad)")
      .def_ro("tau", &TrajectoryArrays::tau, "wheel torques M_ij (n, 4) (N m), eq. 4.4")
      .def_ro("constraint_forces", &TrajectoryArrays::constraint_forces, "lambda (n, 5), eq. 3.13")
      .def_ro("energy", &TrajectoryArrays::energy, "kinetic energy E (n,) (J), eq. 3.8")
      .def_ro("power", &TrajectoryArrays::power, "power of the torques tau . q_N_dot (n,) (W)")
      .def_ro("rigid_beam", &TrajectoryArrays::rigid_beam, "rigid-beam residual (n, 5) (m/s)");

  nb::class_<Trajectory>(m, "Trajectory",
                         "A task performed by a formation with given parameters: the inverse kinematics of "
                         "the formation with the torques (eq. 4.4), the constraint forces (eq. 3.13) and the "
                         "energy (eq. 3.8) at any time.")
      .def(nb::init<const Parameters&, const Task&, double>(), nb::arg("parameters"), nb::arg("task"),
           nb::arg("width") = 0.0,
           "Validates the parameters (ParameterError), the task and its feasibility for the formation "
           "(TrajectoryError). width: rolling-resistance regularisation of the torques (rad/s); use the "
           "simulator's resistance_width for torques that reproduce the motion in simulate().")
      .def(
          "evaluate",
          [](const Trajectory& tr, const ArrayLike& t) {
            Batch b = timeBatch(t, "t");
            b.single = false;  // always arrays with a leading n: the samples are columns
            Output<double> T(b, {}), x(b, {}), y(b, {}), theta(b, {}), v(b, {3}), omega(b, {3}), q(b, {9}),
                q_dot(b, {9}), qN_dot(b, {4}), qN_ddot(b, {4}), nu(b, {4}), nu_dot(b, {4}), delta(b, {}),
                tau(b, {4}), lambda(b, {5}), energy(b, {}), power(b, {}), rigid(b, {5});
            forEach(b, [&](std::size_t i) {
              const TrajectoryPoint s = tr.evaluate(t.data()[i]);
              T.data[i] = s.state.t;
              x.data[i] = s.state.path.x;
              y.data[i] = s.state.path.y;
              theta.data[i] = s.state.path.theta;
              rowOut<3>(v.data, i) << s.state.path.v.value, s.state.path.v.rate, s.state.path.v.accel;
              rowOut<3>(omega.data, i) << s.state.path.omega.value, s.state.path.omega.rate,
                  s.state.path.omega.accel;
              rowOut<9>(q.data, i) = s.state.q;
              rowOut<9>(q_dot.data, i) = s.q_dot;
              rowOut<4>(qN_dot.data, i) = s.state.qN_dot;
              rowOut<4>(qN_ddot.data, i) = s.state.qN_ddot;
              rowOut<4>(nu.data, i) = s.state.robots.nu;
              rowOut<4>(nu_dot.data, i) = s.state.robots.nu_dot;
              delta.data[i] = s.state.robots.steering.delta;
              rowOut<4>(tau.data, i) = s.tau;
              rowOut<5>(lambda.data, i) = s.lambda;
              energy.data[i] = s.energy;
              power.data[i] = s.power;
              rowOut<5>(rigid.data, i) = s.rigidBeam;
            });
            const auto c = [](Output<double>& o) { return nb::cast(o.array); };
            return TrajectoryArrays{c(T),     c(x),     c(y),      c(theta),   c(v),     c(omega),
                                    c(q),     c(q_dot), c(qN_dot), c(qN_ddot), c(nu),    c(nu_dot),
                                    c(delta), c(tau),   c(lambda), c(energy),  c(power), c(rigid)};
          },
          nb::arg("t"),
          "Everything along the trajectory at times t ((n,) or a float, s), as TrajectorySamples.")
      .def(
          "torques",
          [](const Trajectory& tr, const ArrayLike& t) -> Out {
            const Batch b = timeBatch(t, "t");
            Output<double> tau(b, {4});
            forEach(b, [&](std::size_t i) { rowOut<4>(tau.data, i) = tr.torques(t.data()[i]); });
            return tau.array;
          },
          nb::arg("t"), "Wheel torques M_ij (N m) at times t: (4,) for a float, (n, 4) for (n,).")
      .def(
          "sample_times",
          [](const Trajectory& tr, double rate) -> Out {
            const long n = tr.sampleCount(rate);
            Output<double> t(Batch{static_cast<std::size_t>(n), false}, {});
            for (long k = 0; k < n; ++k) t.data[k] = static_cast<double>(k) / rate;
            return t.array;
          },
          nb::arg("rate"),
          "The sample times k / rate over [0, duration] (floor(duration rate) + 1 of them), as "
          "`coopdyn inverse --rate` samples. TrajectoryError unless rate is finite and > 0 Hz.")
      .def_prop_ro(
          "breakpoints",
          [](const Trajectory& tr) {
            const Breakpoints& k = tr.path().breakpoints();
            return std::vector<double>(k.t.begin(), k.t.begin() + k.count);
          },
          "the profiles' knots (s), where the torques' slope jumps: simulate() restarts CVODE there")
      .def_prop_ro("task", &Trajectory::task)
      .def_prop_ro("parameters", &Trajectory::parameters);
}

}  // namespace coopdyn::python
