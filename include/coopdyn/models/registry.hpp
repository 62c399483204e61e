#pragma once
/// @file registry.hpp
/// @brief Every model of the formation, chosen by name in one place
/// (docs/model-contract.md). The tools that choose a model at run time (the
/// command line, the integrator, Python) call visitModel() once and run a
/// template instantiated for that model; none of them branches on a model.
/// Adding a model: its folder, and one entry in RegisteredModels below; the
/// shared test battery (tests/models/) runs on every entry and does not
/// compile for a model without its reference derivations.
///
///     coopdyn::visitModel("pinned", [&](auto tag) {
///       using Model = typename decltype(tag)::Model;   // pinned::PinnedModel
///       const Model model(p);
///       ...
///     });

#include <cstddef>
#include <string>
#include <tuple>
#include <type_traits>
#include <utility>
#include <vector>

#include "coopdyn/core/errors.hpp"
#include "coopdyn/paper/paper_model.hpp"
#include "coopdyn/pinned/pinned_model.hpp"
#include "coopdyn/slot/slot_model.hpp"

namespace coopdyn {

/// The registered models, in double; ModelTraits<M>::Rebind<S> gives each in
/// another scalar.
using RegisteredModels = std::tuple<PaperModel, pinned::PinnedModel, slot::SlotModel>;

/// Number of registered models.
constexpr std::size_t kNumRegisteredModels = std::tuple_size<RegisteredModels>::value;

/// A model class as a value, for the visitor of visitModel().
template <typename M>
struct ModelTag {
  using Model = M;
};

/// A name that no registered model has; the message lists the names.
class UnknownModelError : public Error {
 public:
  /// name: the model name that is not registered (the message lists the registered ones).
  explicit UnknownModelError(const std::string& name);
};

namespace detail {
template <std::size_t... I>
std::vector<std::string> modelNames(std::index_sequence<I...>) {
  return {ModelTraits<std::tuple_element_t<I, RegisteredModels>>::kName...};
}

#if COOPDYN_HAS_EXCEPTIONS
template <std::size_t I, typename F>
decltype(auto) visitModel(const std::string& name, F&& f) {
  using M = std::tuple_element_t<I, RegisteredModels>;
  if constexpr (I + 1 == kNumRegisteredModels) {
    if (name != ModelTraits<M>::kName) throw UnknownModelError(name);
    return f(ModelTag<M>{});
  } else {
    if (name == ModelTraits<M>::kName) return f(ModelTag<M>{});
    return detail::visitModel<I + 1>(name, std::forward<F>(f));
  }
}
#endif
template <typename F, std::size_t... I>
void forEachModel(F& f, std::index_sequence<I...>) {
  (f(ModelTag<std::tuple_element_t<I, RegisteredModels>>{}), ...);
}
}  // namespace detail

/// The registered models' names, in registry order: {"paper", "pinned", ...}.
inline std::vector<std::string> modelNames() {
  return detail::modelNames(std::make_index_sequence<kNumRegisteredModels>{});
}

/// "paper, pinned, ...": the names as one string for messages and help texts.
inline std::string modelNameList() {
  std::string list;
  for (const std::string& name : modelNames()) list += (list.empty() ? "" : ", ") + name;
  return list;
}

inline UnknownModelError::UnknownModelError(const std::string& name)
    : Error("model: unknown model '" + name + "' (registered: " + modelNameList() + ")") {}

/// Calls f(ModelTag<M>{}) for the registered model M named name and returns
/// what it returns (every model's call must return the same type).
/// @throws UnknownModelError for a name no model has (without exceptions
/// there is no visitModel(); forEachModel() needs no name)
#if COOPDYN_HAS_EXCEPTIONS
template <typename F>
decltype(auto) visitModel(const std::string& name, F&& f) {
  return detail::visitModel<0>(name, std::forward<F>(f));
}
#endif

/// Calls f(ModelTag<M>{}) for every registered model M, in registry order.
template <typename F>
void forEachModel(F&& f) {
  detail::forEachModel(f, std::make_index_sequence<kNumRegisteredModels>{});
}

}  // namespace coopdyn
