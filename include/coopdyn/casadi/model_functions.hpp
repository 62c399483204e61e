#pragma once
/// @file model_functions.hpp
/// @brief A registered model as CasADi functions, built from the same
/// templates as the double closed forms (coopdyn/casadi.hpp makes casadi::SX
/// a scalar of every model). The layout (docs/casadi.md):
///
/// - x = (q (kNumCoordinates), q_N_dot (4, rad/s)), tau (4, N m);
/// - f(x, tau) = (q_dot = generalizedVelocity(), q_N_ddot = forwardDynamics(tau));
/// - F(x, tau, dt): one classical Runge-Kutta (RK4) step of f over dt (s);
/// - A_B(x, tau) = (df/dx, df/dtau), by CasADi's symbolic Jacobian;
/// - f_A_B(x, tau) = (f, df/dx, df/dtau) in one function, so that the terms f and
///   its Jacobians share are computed once (what an MPC's linearisation calls);
/// - inverse_dynamics(x, qN_ddot) = tau; forces(x, qN_ddot) = Forces::values();
///   constraint_residual(x) = J(q) q_dot with q_dot = generalizedVelocity()
///   (zero on the model's motions); mass_matrix(x) = M_N (4x4); energy(x) = E.
///
/// With symbolic parameters every function takes a last input p, the
/// physical parameters in the order of parameterNames().

#include <array>
#include <map>
#include <string>
#include <vector>

#include "coopdyn/casadi.hpp"
#include "coopdyn/casadi/generated_c_math.hpp"
#include "coopdyn/casadi/shared_reciprocals.hpp"
#include "coopdyn/core/parameters.hpp"
#include "coopdyn/models/registry.hpp"

namespace coopdyn {
namespace casadi_export {

using SX = casadi::SX;

/// Number of physical parameters in a symbolic parameter vector.
constexpr int kNumPhysicalParameters = 21;

/// The names of the symbolic parameter vector's entries, in order.
inline const std::array<const char*, kNumPhysicalParameters>& parameterNames() {
  static const std::array<const char*, kNumPhysicalParameters> names = {
      "m0",          "m1",  "m11", "I0z", "Iz1", "Iz11", "Ix11", "r",   "l",   "l1",
      "l2",          "f11", "f21", "f12", "f22", "N11",  "N21",  "N12", "N22", "slot_stiffness",
      "slot_damping"};
  return names;
}

/// ParametersT<Scalar> from the vector v (kNumPhysicalParameters entries, v(i)
/// the i-th: an SX column of symbols, or doubles) of parameterNames().
template <typename Scalar, typename Vector>
ParametersT<Scalar> parametersFromVector(const Vector& v) {
  ParametersT<Scalar> p;
  Scalar* scalars[] = {&p.m0, &p.m1, &p.m11, &p.I0z, &p.Iz1, &p.Iz11, &p.Ix11, &p.r, &p.l, &p.l1, &p.l2};
  for (int i = 0; i < 11; ++i) *scalars[i] = Scalar(v(i));
  for (int i = 0; i < kNumWheels; ++i) {
    p.f(i) = Scalar(v(11 + i));
    p.N(i) = Scalar(v(15 + i));
  }
  p.slot_stiffness = Scalar(v(19));
  p.slot_damping = Scalar(v(20));
  return p;
}

/// The vector of parameterNames() (kNumPhysicalParameters) of p.
inline std::vector<double> parameterVector(const Parameters& p) {
  return {p.m0,   p.m1,   p.m11,  p.I0z,  p.Iz1,  p.Iz11,           p.Ix11,
          p.r,    p.l,    p.l1,   p.l2,   p.f(0), p.f(1),           p.f(2),
          p.f(3), p.N(0), p.N(1), p.N(2), p.N(3), p.slot_stiffness, p.slot_damping};
}

/// What the functions are built with.
struct ExportOptions {
  double resistance_width = 0.05;    ///< tanh width of the rolling resistance (rad/s), > 0
  bool symbolic_parameters = false;  ///< the parameters as a last input p instead of constants
};

/// A column SX of Eigen's coefficients.
template <typename Derived>
SX toSX(const Eigen::MatrixBase<Derived>& m) {
  SX out = SX::zeros(m.size(), 1);
  for (Eigen::Index i = 0; i < m.size(); ++i) out(i) = m.coeff(i);
  return out;
}

/// A column of n fresh symbols.
template <int N>
Eigen::Matrix<SX, N, 1> fromSX(const SX& v, int offset = 0) {
  Eigen::Matrix<SX, N, 1> out;
  for (int i = 0; i < N; ++i) out(i) = v(offset + i);
  return out;
}

/// The functions of model Model (double: a RegisteredModels entry) at
/// parameters p, by name: f, F, A_B, f_A_B, inverse_dynamics, forces,
/// constraint_residual, mass_matrix, energy.
template <typename Model>
std::map<std::string, casadi::Function> modelFunctions(const Parameters& p,
                                                       const ExportOptions& options = {}) {
  using SymbolicModel = typename ModelTraits<Model>::template Rebind<SX>;
  constexpr int nq = ModelTraits<Model>::kNumCoordinates;
  constexpr int nx = nq + kNumWheels;
  const SX x = SX::sym("x", nx), tau = SX::sym("tau", kNumWheels), a = SX::sym("qN_ddot", kNumWheels);
  const SX dt = SX::sym("dt"), theta = SX::sym("p", kNumPhysicalParameters);
  const SymbolicModel model = options.symbolic_parameters
                                  ? SymbolicModel::unchecked(parametersFromVector<SX>(theta))
                                  : Model(p).template cast<SX>();
  typename SymbolicModel::Options evaluation;
  evaluation.resistance_width = SX(options.resistance_width);

  // x_dot of the state xs under torques ts.
  const auto dynamics = [&](const SX& xs, const SX& ts) {
    const auto state = model.at(fromSX<nq>(xs), fromSX<kNumWheels>(xs, nq));
    return SX::vertcat(
        {toSX(state.generalizedVelocity()), toSX(state.forwardDynamics(fromSX<kNumWheels>(ts), evaluation))});
  };
  const auto state = model.at(fromSX<nq>(x), fromSX<kNumWheels>(x, nq));
  const SX xdot = dynamics(x, tau);

  std::vector<SX> extra;
  std::vector<std::string> extra_names;
  if (options.symbolic_parameters) {
    extra = {theta};
    extra_names = {"p"};
  }
  const auto with = [&](std::vector<SX> in, std::vector<std::string> names) {
    in.insert(in.end(), extra.begin(), extra.end());
    names.insert(names.end(), extra_names.begin(), extra_names.end());
    return std::make_pair(in, names);
  };
  std::map<std::string, casadi::Function> out;
  const auto add = [&](const std::string& name, const std::vector<SX>& in,
                       const std::vector<std::string>& in_names, const std::vector<SX>& res,
                       const std::vector<std::string>& res_names) {
    const auto [inputs, input_names] = with(in, in_names);
    out.emplace(name, casadi::Function(name, inputs, shareReciprocals(inputs, res), input_names, res_names));
  };

  add("f", {x, tau}, {"x", "tau"}, {xdot}, {"x_dot"});
  // RK4 on the same f: F(x, tau, dt) = x + dt/6 (k1 + 2 k2 + 2 k3 + k4).
  const SX k1 = xdot;
  const SX k2 = dynamics(x + dt / 2 * k1, tau);
  const SX k3 = dynamics(x + dt / 2 * k2, tau);
  const SX k4 = dynamics(x + dt * k3, tau);
  add("F", {x, tau, dt}, {"x", "tau", "dt"}, {x + dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4)}, {"x_next"});
  // Dense (column-major in generated C): a consumer reads A and B without a sparsity pattern.
  const SX A = SX::densify(SX::jacobian(xdot, x)), B = SX::densify(SX::jacobian(xdot, tau));
  add("A_B", {x, tau}, {"x", "tau"}, {A, B}, {"A", "B"});
  add("f_A_B", {x, tau}, {"x", "tau"}, {xdot, A, B}, {"x_dot", "A", "B"});
  add("inverse_dynamics", {x, a}, {"x", "qN_ddot"},
      {toSX(state.inverseDynamics(fromSX<kNumWheels>(a), evaluation))}, {"tau"});
  add("forces", {x, a}, {"x", "qN_ddot"}, {toSX(state.forces(fromSX<kNumWheels>(a), evaluation).values())},
      {"forces"});
  add("constraint_residual", {x}, {"x"}, {toSX(state.constraintResidual(state.generalizedVelocity()))},
      {"residual"});
  const auto M = state.massMatrix();
  SX mass = SX::zeros(kNumWheels, kNumWheels);
  for (int i = 0; i < kNumWheels; ++i)
    for (int j = 0; j < kNumWheels; ++j) mass(i, j) = M(i, j);
  add("mass_matrix", {x}, {"x"}, {mass}, {"M_N"});
  add("energy", {x}, {"x"}, {SX(state.kineticEnergy())}, {"E"});
  return out;
}

/// modelFunctions() of the registered model named model_name.
/// @throws UnknownModelError for a name no model has
inline std::map<std::string, casadi::Function> modelFunctions(const std::string& model_name,
                                                              const Parameters& p,
                                                              const ExportOptions& options = {}) {
  return visitModel(model_name,
                    [&](auto tag) { return modelFunctions<typename decltype(tag)::Model>(p, options); });
}

/// The functions as CasADi's own serialisation (casadi::StringSerializer, one
/// packed std::vector<Function>): Python reads it with
/// casadi.StringDeserializer(text).unpack(), C++ with
/// casadi::StringDeserializer(text).blind_unpack_function_vector(); a file
/// of it with casadi.FileDeserializer(path).unpack().
inline std::string serialize(const std::vector<casadi::Function>& functions) {
  casadi::StringSerializer serializer;
  serializer.pack(functions);
  return serializer.encode();
}

/// Self-contained C for the functions (casadi::CodeGenerator): one C function
/// per casadi::Function, named prefix_<name> (e.g. pinned_f, pinned_A_B),
/// so that the C of several models links into one program, with CasADi's
/// calling convention (docs/casadi.md, "Export").
inline std::string generateC(const std::vector<casadi::Function>& functions, const std::string& prefix) {
  casadi::CodeGenerator generator(prefix + ".c", casadi::Dict{{"with_header", false}});
  // expand() rebuilds the graph: as built (shareReciprocals()), not simplified again.
  const WithoutSimplification without_simplification;
  for (const casadi::Function& f : functions) generator.add(f.expand(prefix + "_" + f.name()));
  return withGeneratedCMath(generator.dump());
}

}  // namespace casadi_export
}  // namespace coopdyn
