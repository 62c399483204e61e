// One Python class per registered model (models/registry.hpp): PaperModel,
// PinnedModel, ... The parameters are validated once; every class has the
// same methods, the members of the model contract (docs/model-contract.md)
// on one state or a batch of states, bound once by bindModel<Model>() for
// every registered model. A model's own choices are keyword arguments where it
// has them (the pinned beam's allocation and stabilization); bindExtras() adds
// what a model offers beyond the contract (the paper's constraint forces, the
// pinned beam's torque family and forces object).

#include <nanobind/nanobind.h>
#include <nanobind/ndarray.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/vector.h>

#include <initializer_list>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "arrays.hpp"
#include "bindings.hpp"
#include "coopdyn/control/controllers.hpp"
#include "coopdyn/control/regressor.hpp"
#include "coopdyn/paper/regressor.hpp"
#include "coopdyn/models/model_options.hpp"
#include "coopdyn/models/registry.hpp"
#include "coopdyn/paper.hpp"
#include "coopdyn/pinned.hpp"

namespace coopdyn::python {

namespace nb = nanobind;

namespace {

/// A further per-state argument of a batched call: (4,) or (n, 4).
struct WheelArg {
  const In& array;
  const char* name;
};

/// f(m, i) (a Rows x Cols Eigen matrix) for every state i of the batch that
/// q (9,) or (n, 9) sets; the wheel arguments must match it. f gets m, a
/// local copy of the model: through a reference to the model object, every
/// store to the output could alias the parameters, and the compiler would
/// recompute their derived constants (r/2, r/(2 l1), ...) for each state.
template <int Rows, int Cols, typename Model, typename F>
Out map(const Model& model, const In& q, std::initializer_list<WheelArg> wheels, const F& f) {
  const Model m = model;
  const Batch b = leadingBatch(q, "q", Model::kNumCoordinates);
  for (const WheelArg& w : wheels) requireBatch(w.array, w.name, kNumWheels, b, "q");
  Output<double> out = Cols == 1 ? Output<double>(b, {Rows}) : Output<double>(b, {Rows, Cols});
  forEach(b, [&](std::size_t i) { rowOut<Rows, Cols>(out.data, i) = f(m, i); });
  return out.array;
}

/// The same for a scalar per state: a float for one state, (n,) for n.
template <typename Model, typename F>
nb::object mapScalar(const Model& model, const In& q, std::initializer_list<WheelArg> wheels, const F& f) {
  const Model m = model;
  const Batch b = leadingBatch(q, "q", Model::kNumCoordinates);
  for (const WheelArg& w : wheels) requireBatch(w.array, w.name, kNumWheels, b, "q");
  if (b.single) return nb::float_(f(m, std::size_t{0}));
  Output<double> out(b, {});
  forEach(b, [&](std::size_t i) { out.data[i] = f(m, i); });
  return nb::cast(out.array);
}

template <typename T>
nb::object scalarOrArray(const Batch& b, Output<T>& out) {
  if (b.single) return nb::cast(out.data[0]);
  return nb::cast(out.array);
}

/// A registered model at fixed parameters (validated once) and a fixed
/// rolling-resistance width: what a Python model object holds.
template <typename ModelT>
struct ModelHandle {
  using Model = ModelT;
  static constexpr int kNumCoordinates = Model::kNumCoordinates;
  Parameters p;
  double width;
  Model model;  ///< built once from p, validated by the constructor
  ModelHandle(const Parameters& params, double w) : p(params), width(w), model(Model::unchecked(params)) {
    p.validate();
    detail::requireWidth(width);
  }
  /// The model's evaluation options at this width.
  typename Model::Options options() const {
    typename Model::Options o{};
    o.resistance_width = width;
    return o;
  }
};
using PaperHandle = ModelHandle<coopdyn::PaperModel>;
using PinnedHandle = ModelHandle<pinned::PinnedModel>;

/// pinned::torqueFamily() per state.
struct TorqueFamilyArrays {
  Out zero_internal, per_newton;
  nb::object perpendicular;  // bool, or (n,) bool
};

/// pinned::forces() per state.
struct ForcesArrays {
  Out F1, F2;
  nb::object internal_force;  // float, or (n,)
  Out Fx, Fy, mu;
};

/// pinned::forwardDynamicsSolution() per state.
struct ForwardSolutionArrays {
  Out qN_ddot;
  nb::object internal_force, perpendicular;  // float and bool, or (n,) each
};

/// What a model offers beyond the contract (none by default).
template <typename Handle>
void bindExtras(nb::class_<Handle>&) {}

/// The paper's model: D(q), C_N, the constraint forces of eq. 3.13 and the
/// names of theta.
void bindExtras(nb::class_<PaperHandle>& cls) {
  using M = PaperHandle;
  cls
      .def(
          "kinematic_matrix",
          [](const M& s, const ArrayLike& q) {
            return map<9, 4>(s, q, {},
                             [&](const M& m, std::size_t i) { return kinematicMatrix(m.p, row<9>(q, i)); });
          },
          nb::arg("q"), "D(q), eq. 2.4: q_dot = D(q) q_N_dot. (9, 4) or (n, 9, 4).")
      .def(
          "C_N",
          [](const M& s, const ArrayLike& q, const ArrayLike& v) {
            return map<4, 4>(s, q, {{v, "qN_dot"}}, [&](const M& m, std::size_t i) {
              return projectedCoriolisMatrix(m.p, row<9>(q, i), row<4>(v, i));
            });
          },
          nb::arg("q"), nb::arg("qN_dot"),
          "C_N(q, q_N_dot) = D^T (M D_dot + C D), eq. 4.3, in closed form; M_N_dot - 2 C_N is "
          "skew-symmetric (eq. 4.5). (4, 4) or (n, 4, 4).")
      .def(
          "constraint_forces",
          [](const M& s, const ArrayLike& q, const ArrayLike& v, const ArrayLike& a) {
            return map<5, 1>(s, q, {{v, "qN_dot"}, {a, "qN_ddot"}}, [&](const M& m, std::size_t i) {
              return constraintForces(m.p, row<9>(q, i), row<4>(v, i), row<4>(a, i));
            });
          },
          nb::arg("q"), nb::arg("qN_dot"), nb::arg("qN_ddot"),
          "The Lagrange multipliers lambda of eq. 3.13, M q_ddot + C q_dot = Q + J^T lambda, along "
          "the motion (units N, N, N m, N m, N m; the rows of J in docs/model.md). (5,) or (n, 5).")
      .def_prop_ro_static(
          "dynamic_parameter_names",
          [](nb::handle) {
            const auto& names = dynamicParameterNames();
            return std::vector<std::string>(names.begin(), names.end());
          },
          "the names of theta's entries, in index order");
}

/// The pinned beam's types: its allocation of the internal force, its torque
/// family, forces and forward solution.
void bindPinnedTypes(nb::module_& m) {
  nb::enum_<pinned::AllocationRule>(m, "AllocationRule",
                                    "How the pinned beam's inverse dynamics chooses the internal force s.")
      .value("ZERO_INTERNAL_FORCE", pinned::AllocationRule::kZeroInternalForce,
             "s = 0: F_1 . e(phi) = F_2 . e(phi) (the grasp-matrix pseudo-inverse)")
      .value("INTERNAL_FORCE", pinned::AllocationRule::kInternalForce, "a prescribed s (N, tension positive)")
      .value("MINIMUM_TORQUE", pinned::AllocationRule::kMinimumTorque,
             "the s that minimises |tau| (s = 0 on the perpendicular set)");

  nb::class_<pinned::Allocation>(m, "Allocation", "An allocation rule of the internal force, and its s.")
      .def(nb::init<>(), "zero internal force")
      .def_static("zero_internal_force", &pinned::Allocation::zeroInternalForce, "s = 0")
      .def_static("prescribed_internal_force", &pinned::Allocation::prescribedInternalForce, nb::arg("s"),
                  "a prescribed internal force s (N, tension positive)")
      .def_static("minimum_torque", &pinned::Allocation::minimumTorque, "the s that minimises |tau|")
      .def_rw("rule", &pinned::Allocation::rule)
      .def_rw("internal_force", &pinned::Allocation::internal_force, "s (N), used by INTERNAL_FORCE");

  nb::class_<TorqueFamilyArrays>(m, "TorqueFamily",
                                 "The torques of a pinned-beam motion for every internal force s: "
                                 "tau(s) = zero_internal + s * per_newton.")
      .def_ro("zero_internal", &TorqueFamilyArrays::zero_internal,
              "tau(0) (N m), resistance included; (4,) or (n, 4)")
      .def_ro("per_newton", &TorqueFamilyArrays::per_newton,
              "w = (r/2)(cos gamma_1, cos gamma_1, -cos gamma_2, -cos gamma_2) (N m per N); (4,) or (n, 4)")
      .def_ro("perpendicular", &TorqueFamilyArrays::perpendicular,
              "on the perpendicular set (w = 0); bool or (n,)");

  nb::class_<ForcesArrays>(m, "PinnedForces",
                           "The forces of a pinned-beam motion at one internal force (pinned/forces.hpp); "
                           "one row per state for a batch.")
      .def_ro("F1", &ForcesArrays::F1, "force of robot 1 on the beam at A_1 (N, world frame); (2,) or (n, 2)")
      .def_ro("F2", &ForcesArrays::F2, "force of robot 2 on the beam at A_2 (N, world frame); (2,) or (n, 2)")
      .def_ro("internal_force", &ForcesArrays::internal_force,
              "s = (F_1 - F_2) . e(phi) / 2 (N, tension positive)")
      .def_ro("Fx", &ForcesArrays::Fx,
              "ground force on each wheel along its robot's heading (N); (4,) or (n, 4)")
      .def_ro("Fy", &ForcesArrays::Fy, "lateral ground force on robot j along n(beta_j) (N); (2,) or (n, 2)")
      .def_ro("mu", &ForcesArrays::mu,
              "friction demand |(Fx_ij, Fy_ij)| / N_ij of each wheel; (4,) or (n, 4)");

  nb::class_<ForwardSolutionArrays>(
      m, "PinnedForwardSolution",
      "Wheel accelerations of the pinned beam and the internal force that produces them.")
      .def_ro("qN_ddot", &ForwardSolutionArrays::qN_ddot, "wheel accelerations (rad/s^2); (4,) or (n, 4)")
      .def_ro("internal_force", &ForwardSolutionArrays::internal_force, "s (N); 0 on the perpendicular set")
      .def_ro("perpendicular", &ForwardSolutionArrays::perpendicular,
              "the state is on the perpendicular set");
}

/// The pinned beam: its torque family, its forces as an object, the friction
/// demand and the forward solution with the perpendicular flag.
void bindExtras(nb::class_<PinnedHandle>& cls) {
  using M = PinnedHandle;
  cls
      .def(
          "torque_family",
          [](const M& s, const ArrayLike& q, const ArrayLike& v, const ArrayLike& a) {
            const M m = s;  // a local copy, as in map()
            const Batch b = leadingBatch(q, "q", kNumCoordinates);
            requireBatch(v, "qN_dot", kNumWheels, b, "q");
            requireBatch(a, "qN_ddot", kNumWheels, b, "q");
            Output<double> zero(b, {4}), per(b, {4});
            Output<bool> perpendicular(b, {});
            forEach(b, [&](std::size_t i) {
              const pinned::TorqueFamilyT<double> f =
                  pinned::torqueFamily(m.p, row<9>(q, i), row<4>(v, i), row<4>(a, i), m.width);
              rowOut<4>(zero.data, i) = f.zero_internal;
              rowOut<4>(per.data, i) = f.per_newton;
              perpendicular.data[i] = f.perpendicular;
            });
            return TorqueFamilyArrays{nb::cast(zero.array), nb::cast(per.array),
                                      scalarOrArray(b, perpendicular)};
          },
          nb::arg("q"), nb::arg("qN_dot"), nb::arg("qN_ddot"),
          "The torque family of a feasible motion: tau(s) = T^T (K nu_dot + h + s g) + N f sign(q_N_dot).")
      .def(
          "forces",
          [](const M& s, const ArrayLike& q, const ArrayLike& v, const ArrayLike& a,
             const pinned::Allocation& rule) {
            const M m = s;  // a local copy, as in map()
            const Batch b = leadingBatch(q, "q", kNumCoordinates);
            requireBatch(v, "qN_dot", kNumWheels, b, "q");
            requireBatch(a, "qN_ddot", kNumWheels, b, "q");
            Output<double> F1(b, {2}), F2(b, {2}), internal(b, {}), Fx(b, {4}), Fy(b, {2}), mu(b, {4});
            forEach(b, [&](std::size_t i) {
              const auto qi = row<9>(q, i);
              const auto vi = row<4>(v, i);
              const auto ai = row<4>(a, i);
              const double si = pinned::torqueFamily(m.p, qi, vi, ai, m.width).internalForce(rule);
              const pinned::Forces f = pinned::forces(m.p, qi, vi, ai, si);
              rowOut<2>(F1.data, i) = f.F1;
              rowOut<2>(F2.data, i) = f.F2;
              internal.data[i] = f.internal_force;
              rowOut<4>(Fx.data, i) = f.Fx;
              rowOut<2>(Fy.data, i) = f.Fy;
              rowOut<4>(mu.data, i) = f.mu;
            });
            return ForcesArrays{nb::cast(F1.array), nb::cast(F2.array), scalarOrArray(b, internal),
                                nb::cast(Fx.array), nb::cast(Fy.array), nb::cast(mu.array)};
          },
          nb::arg("q"), nb::arg("qN_dot"), nb::arg("qN_ddot"), nb::arg("allocation") = pinned::Allocation{},
          "Pin forces F_1, F_2, the internal force, the wheels' ground forces Fx, Fy and the friction "
          "demand mu of a feasible motion, at the internal force the allocation picks (the same as "
          "inverse_dynamics with that allocation).")
      .def(
          "friction_demand",
          [](const M& s, const ArrayLike& q, const ArrayLike& v, const ArrayLike& a,
             const pinned::Allocation& rule) {
            return map<4, 1>(s, q, {{v, "qN_dot"}, {a, "qN_ddot"}}, [&](const M& m, std::size_t i) {
              const auto qi = row<9>(q, i);
              const auto vi = row<4>(v, i);
              const auto ai = row<4>(a, i);
              const double si = pinned::torqueFamily(m.p, qi, vi, ai, m.width).internalForce(rule);
              return pinned::forces(m.p, qi, vi, ai, si).mu;
            });
          },
          nb::arg("q"), nb::arg("qN_dot"), nb::arg("qN_ddot"), nb::arg("allocation") = pinned::Allocation{},
          "mu_ij = |(Fx_ij, Fy_ij)| / N_ij, the least friction coefficient at which each wheel does "
          "not slip (forces().mu). (4,) or (n, 4).")
      .def(
          "forward_dynamics_solution",
          [](const M& s, const ArrayLike& q, const ArrayLike& v, const ArrayLike& tau, double stabilization) {
            const M m = s;  // a local copy, as in map()
            const Batch b = leadingBatch(q, "q", kNumCoordinates);
            requireBatch(v, "qN_dot", kNumWheels, b, "q");
            requireBatch(tau, "tau", kNumWheels, b, "q");
            Output<double> acc(b, {4}), internal(b, {});
            Output<bool> perpendicular(b, {});
            forEach(b, [&](std::size_t i) {
              const pinned::ForwardSolution f = pinned::forwardDynamicsSolution(
                  m.p, row<9>(q, i), row<4>(v, i), row<4>(tau, i), m.width, stabilization);
              rowOut<4>(acc.data, i) = f.qN_ddot;
              internal.data[i] = f.internal_forces(0);
              perpendicular.data[i] = f.perpendicular;
            });
            return ForwardSolutionArrays{nb::cast(acc.array), scalarOrArray(b, internal),
                                         scalarOrArray(b, perpendicular)};
          },
          nb::arg("q"), nb::arg("qN_dot"), nb::arg("tau"), nb::arg("stabilization") = 0.0,
          "forward_dynamics with the internal force s (N) and whether the state is on the perpendicular "
          "set.");
}

/// "PaperModel" for "paper": the Python class of a registered model.
std::string className(const char* name) {
  std::string s(name);
  if (!s.empty() && s[0] >= 'a' && s[0] <= 'z') s[0] = static_cast<char>(s[0] - 'a' + 'A');
  return s + "Model";
}

/// (k,) per state for a vector of a model-dependent size k (0 allowed): (k,)
/// for one state, (n, k) for n.
template <int K, typename Handle, typename F>
Out mapVector(const Handle& h, const In& q, std::initializer_list<WheelArg> wheels, const F& f) {
  if constexpr (K == 0) {
    const Batch b = leadingBatch(q, "q", Handle::kNumCoordinates);
    for (const WheelArg& w : wheels) requireBatch(w.array, w.name, kNumWheels, b, "q");
    Output<double> out(b, {0});
    return out.array;
  } else {
    return map<K, 1>(h, q, wheels, f);
  }
}

/// The contract's members (docs/model-contract.md) as methods of the Python
/// class of Model, the same for every registered model.
template <typename Model>
void bindModel(nb::module_& m) {
  using H = ModelHandle<Model>;
  using Traits = ModelTraits<Model>;
  using Options = typename Model::Options;
  using Forces = typename Traits::Forces;
  // static: Clang 14 rejects row<4>(v, i) in the lambdas below once they
  // capture a plain constexpr local (row<N>) implicitly.
  static constexpr int N = Model::kNumCoordinates;
  static constexpr int K = Model::kNumInternalForces;
  static constexpr int C = Model::kNumConstraints;
  static constexpr int P = Model::kNumDynamicParameters;
  static const std::string name = className(Traits::kName);
  static const std::string doc =
      "The " + modelDescription(Traits::kName) + " (registry name '" + Traits::kName +
      "'; docs/model-contract.md) at fixed parameters. q has " + std::to_string(N) +
      " coordinates. Every method takes one state (q (" + std::to_string(N) +
      ",), wheel vectors (4,)) or a batch (q (n, " + std::to_string(N) +
      "), wheel vectors (n, 4)) and returns one result per state; a batch is one C++ loop with the GIL "
      "released. Wheel order [11, 21, 12, 22].";
  auto cls = nb::class_<H>(m, name.c_str(), doc.c_str());
  cls.def(nb::init<const Parameters&, double>(), nb::arg("parameters"), nb::arg("width") = 0.0,
          "Validates the parameters (ParameterError) and keeps a copy.\n\n"
          "width: rolling-resistance regularisation (rad/s) used by inverse and forward dynamics "
          "and the regressor: sign(w) ~ tanh(w / width); 0, the default, is the exact sign.")
      .def_prop_ro(
          "parameters", [](const H& s) { return s.p; }, "a copy of the (validated) parameters")
      .def_ro("width", &H::width, "rolling-resistance regularisation (rad/s), 0 = exact sign")
      .def_prop_ro_static(
          "name", [](nb::handle) { return std::string(Traits::kName); }, "the registry's name of the model")
      .def_prop_ro_static(
          "num_coordinates", [](nb::handle) { return N; }, "the size of q")
      .def_prop_ro_static(
          "num_internal_forces", [](nb::handle) { return K; },
          "torque directions that move nothing (the size of speed_residual)")
      .def_prop_ro_static(
          "force_names",
          [](nb::handle) {
            const auto& names = Forces::names();
            return std::vector<std::string>(names.begin(), names.end());
          },
          "the names of force_values()' entries, in order")
      .def(
          "M_N",
          [](const H& s, const ArrayLike& q) {
            const WheelVector zero = WheelVector::Zero();
            return map<4, 4>(s, q, {}, [&](const H& h, std::size_t i) {
              return h.model.at(row<N>(q, i), zero).massMatrix();
            });
          },
          nb::arg("q"),
          "M_N(q), the mass matrix in the wheel angles (symmetric positive definite, kg m^2). "
          "(4, 4) or (n, 4, 4).")
      .def(
          "bias",
          [](const H& s, const ArrayLike& q, const ArrayLike& v) {
            return map<4, 1>(s, q, {{v, "qN_dot"}}, [&](const H& h, std::size_t i) {
              return h.model.at(row<N>(q, i), row<4>(v, i)).bias();
            });
          },
          nb::arg("q"), nb::arg("qN_dot"),
          "The torques at q_N_ddot = 0 without rolling resistance (N m): velocity products and the "
          "model's springs and dampers (C_N q_N_dot for the paper's model, eq. 4.4). (4,) or (n, 4).")
      .def(
          "generalized_velocity",
          [](const H& s, const ArrayLike& q, const ArrayLike& v) {
            return map<N, 1>(s, q, {{v, "qN_dot"}}, [&](const H& h, std::size_t i) {
              return h.model.at(row<N>(q, i), row<4>(v, i)).generalizedVelocity();
            });
          },
          nb::arg("q"), nb::arg("qN_dot"), "q_dot from the wheel speeds (eq. 2.3 for the paper's model).")
      .def(
          "generalized_acceleration",
          [](const H& s, const ArrayLike& q, const ArrayLike& v, const ArrayLike& a) {
            return map<N, 1>(s, q, {{v, "qN_dot"}, {a, "qN_ddot"}}, [&](const H& h, std::size_t i) {
              return h.model.at(row<N>(q, i), row<4>(v, i)).generalizedAcceleration(row<4>(a, i));
            });
          },
          nb::arg("q"), nb::arg("qN_dot"), nb::arg("qN_ddot"),
          "q_ddot from the wheel speeds and accelerations.")
      .def(
          "constraint_residual",
          [](const H& s, const ArrayLike& q, const ArrayLike& q_dot) {
            const Batch b = leadingBatch(q, "q", N);
            requireBatch(q_dot, "q_dot", N, b, "q");
            Output<double> out(b, {C});
            const Model& model = s.model;
            const WheelVector zero = WheelVector::Zero();
            forEach(b, [&](std::size_t i) {
              rowOut<C>(out.data, i) = model.at(row<N>(q, i), zero).constraintResidual(row<N>(q_dot, i));
            });
            return Out(out.array);
          },
          nb::arg("q"), nb::arg("q_dot"), "J(q) q_dot: zero on the model's motions.")
      .def(
          "kinetic_energy",
          [](const H& s, const ArrayLike& q, const ArrayLike& v) {
            return mapScalar(s, q, {{v, "qN_dot"}}, [&](const H& h, std::size_t i) {
              return h.model.at(row<N>(q, i), row<4>(v, i)).kineticEnergy();
            });
          },
          nb::arg("q"), nb::arg("qN_dot"), "E (J), eq. 3.8 on the model's constraints. A float or (n,).")
      .def(
          "kinetic_energy_rate",
          [](const H& s, const ArrayLike& q, const ArrayLike& v, const ArrayLike& a) {
            return mapScalar(s, q, {{v, "qN_dot"}, {a, "qN_ddot"}}, [&](const H& h, std::size_t i) {
              return h.model.at(row<N>(q, i), row<4>(v, i)).kineticEnergyRate(row<4>(a, i));
            });
          },
          nb::arg("q"), nb::arg("qN_dot"), nb::arg("qN_ddot"), "dE/dt (W). A float or (n,).")
      .def(
          "speed_residual",
          [](const H& s, const ArrayLike& q, const ArrayLike& v) {
            return mapVector<K>(s, q, {{v, "qN_dot"}}, [&](const H& h, std::size_t i) {
              return h.model.at(row<N>(q, i), row<4>(v, i)).speedResidual();
            });
          },
          nb::arg("q"), nb::arg("qN_dot"),
          "The speed residuals (m/s, num_internal_forces of them): zero for wheel speeds the model can "
          "have (the pinned beam's g . nu). (k,) or (n, k).")
      .def(
          "acceleration_residual",
          [](const H& s, const ArrayLike& q, const ArrayLike& v, const ArrayLike& a) {
            return mapVector<K>(s, q, {{v, "qN_dot"}, {a, "qN_ddot"}}, [&](const H& h, std::size_t i) {
              return h.model.at(row<N>(q, i), row<4>(v, i)).accelerationResidual(row<4>(a, i));
            });
          },
          nb::arg("q"), nb::arg("qN_dot"), nb::arg("qN_ddot"),
          "The acceleration residuals (m/s^2): zero for accelerations that keep feasible speeds feasible. "
          "(k,) or (n, k).")
      .def(
          "feasible_wheel_speeds",
          [](const H& s, const ArrayLike& q, const ArrayLike& v) {
            return map<4, 1>(s, q, {{v, "qN_dot"}}, [&](const H& h, std::size_t i) {
              return WheelVector(h.model.at(row<N>(q, i), row<4>(v, i)).feasibleWheelSpeeds());
            });
          },
          nb::arg("q"), nb::arg("qN_dot"),
          "The nearest wheel speeds the model can have (rad/s). (4,) or (n, 4).")
      .def(
          "feasible_acceleration",
          [](const H& s, const ArrayLike& q, const ArrayLike& v, const ArrayLike& a) {
            return map<4, 1>(s, q, {{v, "qN_dot"}, {a, "qN_ddot"}}, [&](const H& h, std::size_t i) {
              return h.model.at(row<N>(q, i), row<4>(v, i)).feasibleAcceleration(row<4>(a, i));
            });
          },
          nb::arg("q"), nb::arg("qN_dot"), nb::arg("qN_ddot"),
          "The nearest accelerations that keep the speeds feasible (rad/s^2). (4,) or (n, 4).")
      .def(
          "reference_regressor",
          [](const H& s, const ArrayLike& q, const ArrayLike& v, const ArrayLike& vr, const ArrayLike& ar) {
            return map<4, P>(s, q, {{v, "qN_dot"}, {vr, "qNr_dot"}, {ar, "qNr_ddot"}},
                             [&](const H& h, std::size_t i) {
                               return h.model.at(row<N>(q, i), row<4>(v, i))
                                   .referenceRegressor(row<4>(vr, i), row<4>(ar, i), h.options());
                             });
          },
          nb::arg("q"), nb::arg("qN_dot"), nb::arg("qNr_dot"), nb::arg("qNr_ddot"),
          "Y(q, q_N_dot, q_Nr_dot, q_Nr_ddot): Y theta = M_N q_Nr_ddot + C_N q_Nr_dot + ... (the Slotine-Li "
          "form). (4, P) or (n, 4, P).")
      .def(
          "theta",
          [](const H& s) -> Out {
            Output<double> out(Batch{}, {P});
            Eigen::Map<Eigen::Matrix<double, P, 1>>(out.data) = s.model.theta();
            return out.array;
          },
          "theta: the model's dynamic parameters (Y theta = tau)")
      .def(
          "dynamic_parameters",
          [](const H& s) -> Out {
            Output<double> out(Batch{}, {P});
            Eigen::Map<Eigen::Matrix<double, P, 1>>(out.data) = s.model.theta();
            return out.array;
          },
          "theta, as theta()");

  // The evaluations that take the model's own choices: inverse dynamics,
  // forces and the regressor the allocation of the internal force (where the
  // model has one), forward dynamics the stabilization (where it has one).
  if constexpr (HasAllocation<Options>::value) {
    using Allocation = std::decay_t<decltype(std::declval<Options&>().allocation)>;
    const auto with = [](const H& h, const Allocation& allocation) {
      Options o = h.options();
      o.allocation = allocation;
      return o;
    };
    cls.def(
           "inverse_dynamics",
           [with](const H& s, const ArrayLike& q, const ArrayLike& v, const ArrayLike& a,
                  const Allocation& allocation) {
             const Options o = with(s, allocation);
             return map<4, 1>(s, q, {{v, "qN_dot"}, {a, "qN_ddot"}}, [&](const H& h, std::size_t i) {
               return h.model.at(row<N>(q, i), row<4>(v, i)).inverseDynamics(row<4>(a, i), o);
             });
           },
           nb::arg("q"), nb::arg("qN_dot"), nb::arg("qN_ddot"), nb::arg("allocation") = Allocation{},
           "Wheel driving torques M_ij (N m) of a feasible motion with the internal force the allocation "
           "picks (zero internal force by default). (4,) or (n, 4).")
        .def(
            "force_values",
            [with](const H& s, const ArrayLike& q, const ArrayLike& v, const ArrayLike& a,
                   const Allocation& allocation) {
              const Options o = with(s, allocation);
              return map<Forces::kSize, 1>(
                  s, q, {{v, "qN_dot"}, {a, "qN_ddot"}}, [&](const H& h, std::size_t i) {
                    return h.model.at(row<N>(q, i), row<4>(v, i)).forces(row<4>(a, i), o).values();
                  });
            },
            nb::arg("q"), nb::arg("qN_dot"), nb::arg("qN_ddot"), nb::arg("allocation") = Allocation{},
            "The forces the model reports, named by force_names. (k,) or (n, k).")
        .def(
            "regressor",
            [with](const H& s, const ArrayLike& q, const ArrayLike& v, const ArrayLike& a,
                   const Allocation& allocation) {
              const Options o = with(s, allocation);
              return map<4, P>(s, q, {{v, "qN_dot"}, {a, "qN_ddot"}}, [&](const H& h, std::size_t i) {
                return h.model.at(row<N>(q, i), row<4>(v, i)).regressor(row<4>(a, i), o);
              });
            },
            nb::arg("q"), nb::arg("qN_dot"), nb::arg("qN_ddot"), nb::arg("allocation") = Allocation{},
            "Y(q, q_N_dot, q_N_ddot) with Y theta = inverse_dynamics. (4, P) or (n, 4, P).");
  } else {
    cls.def(
           "inverse_dynamics",
           [](const H& s, const ArrayLike& q, const ArrayLike& v, const ArrayLike& a) {
             const Options o = s.options();
             return map<4, 1>(s, q, {{v, "qN_dot"}, {a, "qN_ddot"}}, [&](const H& h, std::size_t i) {
               return h.model.at(row<N>(q, i), row<4>(v, i)).inverseDynamics(row<4>(a, i), o);
             });
           },
           nb::arg("q"), nb::arg("qN_dot"), nb::arg("qN_ddot"),
           "Wheel driving torques M_ij (N m) that produce q_N_ddot (rad/s^2) at (q, q_N_dot (rad/s)) "
           "(eq. 4.4 for the paper's model). (4,) or (n, 4).")
        .def(
            "force_values",
            [](const H& s, const ArrayLike& q, const ArrayLike& v, const ArrayLike& a) {
              const Options o = s.options();
              return map<Forces::kSize, 1>(
                  s, q, {{v, "qN_dot"}, {a, "qN_ddot"}}, [&](const H& h, std::size_t i) {
                    return h.model.at(row<N>(q, i), row<4>(v, i)).forces(row<4>(a, i), o).values();
                  });
            },
            nb::arg("q"), nb::arg("qN_dot"), nb::arg("qN_ddot"),
            "The forces the model reports, named by force_names. (k,) or (n, k).")
        .def(
            "regressor",
            [](const H& s, const ArrayLike& q, const ArrayLike& v, const ArrayLike& a) {
              const Options o = s.options();
              return map<4, P>(s, q, {{v, "qN_dot"}, {a, "qN_ddot"}}, [&](const H& h, std::size_t i) {
                return h.model.at(row<N>(q, i), row<4>(v, i)).regressor(row<4>(a, i), o);
              });
            },
            nb::arg("q"), nb::arg("qN_dot"), nb::arg("qN_ddot"),
            "Y(q, q_N_dot, q_N_ddot) with Y theta = inverse_dynamics. (4, P) or (n, 4, P).");
  }
  if constexpr (HasStabilization<Options>::value) {
    cls.def(
        "forward_dynamics",
        [](const H& s, const ArrayLike& q, const ArrayLike& v, const ArrayLike& tau, double stabilization) {
          Options o = s.options();
          o.stabilization = stabilization;
          return map<4, 1>(s, q, {{v, "qN_dot"}, {tau, "tau"}}, [&](const H& h, std::size_t i) {
            return h.model.at(row<N>(q, i), row<4>(v, i)).forwardDynamics(row<4>(tau, i), o);
          });
        },
        nb::arg("q"), nb::arg("qN_dot"), nb::arg("tau"), nb::arg("stabilization") = 0.0,
        "Wheel accelerations q_N_ddot (rad/s^2) under torques tau (N m); stabilization k (1/s) is "
        "Baumgarte's term on the speed residuals. (4,) or (n, 4).");
  } else {
    cls.def(
        "forward_dynamics",
        [](const H& s, const ArrayLike& q, const ArrayLike& v, const ArrayLike& tau) {
          const Options o = s.options();
          return map<4, 1>(s, q, {{v, "qN_dot"}, {tau, "tau"}}, [&](const H& h, std::size_t i) {
            return h.model.at(row<N>(q, i), row<4>(v, i)).forwardDynamics(row<4>(tau, i), o);
          });
        },
        nb::arg("q"), nb::arg("qN_dot"), nb::arg("tau"),
        "Wheel accelerations q_N_ddot (rad/s^2) under torques tau (N m) (eq. 4.4 for the paper's model). "
        "(4,) or (n, 4).");
  }
  bindExtras(cls);
}

}  // namespace

void bindModels(nb::module_& m) {
  bindPinnedTypes(m);
  forEachModel([&](auto tag) { bindModel<typename decltype(tag)::Model>(m); });
}

}  // namespace coopdyn::python
