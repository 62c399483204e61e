#pragma once
/// @file shared_reciprocals.hpp
/// @brief Divisions by one denominator as products with one reciprocal, in an
/// SX expression graph (what the generated C of a Jacobian spends its time on).
///
/// A symbolic Jacobian of a quotient u / d has many terms divided by the same
/// d (d(u/d) = du / d - (u / d) dd / d): the models' 4x4 solves become some
/// 70 divisions by two pivots. A division costs about ten multiplications
/// (its throughput and latency), so each denominator that divides more than
/// once is inverted once, 1 / d, and its quotients become products; a
/// division by a constant c becomes a product with the constant 1 / c. Each
/// result changes by at most one rounding of the reciprocal (relative 2^-53).

#include <casadi/casadi.hpp>
#include <map>
#include <vector>

namespace coopdyn {
namespace casadi_export {

/// CasADi's simplifications on the fly (casadi::GlobalOptions) off while it
/// lives: they turn u * (1 / d) back into u / d when an expression is built
/// or a function is expanded (casadi::Function::expand() rebuilds its graph).
/// Not thread-safe: the option is global.
class WithoutSimplification {
 public:
  WithoutSimplification() : was_(casadi::GlobalOptions::getSimplificationOnTheFly()) {
    casadi::GlobalOptions::setSimplificationOnTheFly(false);
  }
  ~WithoutSimplification() { casadi::GlobalOptions::setSimplificationOnTheFly(was_); }
  WithoutSimplification(const WithoutSimplification&) = delete;
  WithoutSimplification& operator=(const WithoutSimplification&) = delete;

 private:
  bool was_;
};

/// outputs, as functions of inputs (symbols, as for casadi::Function), with
/// every denominator that divides twice or more and every constant
/// denominator replaced by its reciprocal times (the same sizes and
/// sparsity; the graph is rebuilt from casadi::Function's instructions
/// WithoutSimplification(): not thread-safe).
inline std::vector<casadi::SX> shareReciprocals(const std::vector<casadi::SX>& inputs,
                                                const std::vector<casadi::SX>& outputs) {
  using casadi::SX;
  using casadi::SXElem;
  const casadi::Function graph("shareReciprocals", inputs, SX::cse(outputs));
  const casadi_int n = graph.n_instructions();
  // Which instruction defines each work register's value when an instruction
  // reads it, and how many divisions read each defining instruction's value.
  std::vector<casadi_int> definedBy(static_cast<std::size_t>(graph.sz_w()), -1);
  std::vector<casadi_int> denominatorOf(static_cast<std::size_t>(n), -1);
  std::map<casadi_int, int> divisions;
  for (casadi_int k = 0; k < n; ++k) {
    const casadi_int op = graph.instruction_id(k);
    const std::vector<casadi_int> in = graph.instruction_input(k);
    if (op == casadi::OP_DIV) {
      denominatorOf[static_cast<std::size_t>(k)] = definedBy[static_cast<std::size_t>(in[1])];
      ++divisions[denominatorOf[static_cast<std::size_t>(k)]];
    }
    if (op != casadi::OP_OUTPUT) definedBy[static_cast<std::size_t>(graph.instruction_output(k)[0])] = k;
  }

  // The graph is simplified already; rebuilt with simplifications, u * (1 / d)
  // would become u / d again.
  const WithoutSimplification without_simplification;
  std::vector<SX> out;
  for (const SX& o : outputs) out.push_back(SX(o.sparsity(), 0.0));
  std::vector<SXElem> w(static_cast<std::size_t>(graph.sz_w()));
  std::map<casadi_int, SXElem> reciprocal;  // of the value instruction k defines
  for (casadi_int k = 0; k < n; ++k) {
    const casadi_int op = graph.instruction_id(k);
    const std::vector<casadi_int> in = graph.instruction_input(k);
    const std::vector<casadi_int> res = graph.instruction_output(k);
    SXElem result;
    switch (op) {
      case casadi::OP_CONST:
        result = SXElem(graph.instruction_constant(k));
        break;
      case casadi::OP_INPUT:
        result = inputs[static_cast<std::size_t>(in[0])].nonzeros()[static_cast<std::size_t>(in[1])];
        break;
      case casadi::OP_OUTPUT:
        out[static_cast<std::size_t>(res[0])].nonzeros()[static_cast<std::size_t>(res[1])] =
            w[static_cast<std::size_t>(in[0])];
        continue;
      case casadi::OP_DIV: {
        const SXElem& u = w[static_cast<std::size_t>(in[0])];
        const SXElem& d = w[static_cast<std::size_t>(in[1])];
        const casadi_int by = denominatorOf[static_cast<std::size_t>(k)];
        if (d.is_constant()) {
          result = u * SXElem(1.0 / static_cast<double>(d));
        } else if (divisions[by] >= 2) {
          auto it = reciprocal.find(by);
          if (it == reciprocal.end()) it = reciprocal.emplace(by, SXElem(1.0) / d).first;
          result = u * it->second;
        } else {
          result = u / d;
        }
        break;
      }
      default:
        if (casadi::casadi_math<double>::ndeps(op) == 2) {
          result = SXElem::binary(op, w[static_cast<std::size_t>(in[0])], w[static_cast<std::size_t>(in[1])]);
        } else {
          result = SXElem::unary(op, w[static_cast<std::size_t>(in[0])]);
        }
    }
    w[static_cast<std::size_t>(res[0])] = result;
  }
  return out;
}

}  // namespace casadi_export
}  // namespace coopdyn
