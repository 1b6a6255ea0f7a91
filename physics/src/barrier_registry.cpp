// The barrier-model registry (barrier_model.hpp): the one place where the built-in models are
// registered by name, as the first rows of the same table a program's own models join. A
// model's handle is its row's index with its traits (model/barrier_traits.hpp).
#include <utility>

#include "stringnet/model/named_registry.hpp"
#include "stringnet/model/names.hpp"
#include "world_impl.hpp"

namespace stringnet::physics {
namespace {

struct Row {
  BarrierTraits traits;
  BarrierFactory build;
};

using Registry = NamedRegistry<Row>;

// The built-ins at the indices their handles name, in the order of model/names.hpp.
Registry& registry() {
  static Registry r(
      {{name_of(BarrierModel::ideal), {BarrierModel::ideal.traits, detail::build_ideal}},
       {name_of(BarrierModel::elastic), {BarrierModel::elastic.traits, detail::build_elastic}},
       {name_of(BarrierModel::rope), {BarrierModel::rope.traits, detail::build_rope}}});
  static_assert(BarrierModel::ideal.index == 0 && BarrierModel::elastic.index == 1 &&
                BarrierModel::rope.index == 2);
  return r;
}

/// The row of a handle the registry gave; nothing for any other.
std::optional<Registry::Entries::value_type> row_of(BarrierModel model) {
  if (model.index < 0) return std::nullopt;
  auto e = registry().at(static_cast<std::size_t>(model.index));
  if (!e || !(e->second.traits == model.traits)) return std::nullopt;
  return e;
}

}  // namespace

std::optional<BarrierModel> register_barrier_model(const std::string& name, BarrierTraits traits,
                                                   BarrierFactory build) {
  if (name.empty() || !build) return std::nullopt;
  const std::optional<std::size_t> i = registry().add(name, Row{traits, std::move(build)});
  if (!i) return std::nullopt;
  return BarrierModel{static_cast<int>(*i), traits};
}

std::optional<BarrierModel> find_barrier_model(const std::string& name) {
  const std::optional<std::size_t> i = registry().index_of(name);
  if (!i) return std::nullopt;
  return BarrierModel{static_cast<int>(*i), registry().at(*i)->second.traits};
}

std::string barrier_model_name(BarrierModel model) {
  const auto row = row_of(model);
  return row ? row->first : "?";
}

std::vector<std::string> barrier_model_names() { return registry().names(); }

std::string barrier_model_names_list() { return registry().names_list(); }

BarrierFactory detail::barrier_factory(BarrierModel model) {
  const auto row = row_of(model);
  return row ? row->second.build : BarrierFactory{};
}

}  // namespace stringnet::physics
