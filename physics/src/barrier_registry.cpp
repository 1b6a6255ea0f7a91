// The barrier-model registry (barrier_model.hpp): the one place where the built-in models are
// registered by name, through the same add as a program's own.
#include <cassert>
#include <mutex>
#include <utility>

#include "stringnet/model/names.hpp"
#include "world_impl.hpp"

namespace stringnet::physics {
namespace {

struct Entry {
  std::string name;
  BarrierModel model;
  BarrierFactory build;
};

// Safe to use from several threads (sweeps attach strings on worker threads).
class Registry {
 public:
  Registry() {
    add_builtin(BarrierModel::ideal, detail::build_ideal);
    add_builtin(BarrierModel::elastic, detail::build_elastic);
    add_builtin(BarrierModel::rope, detail::build_rope);
  }

  /// The new model's handle: the next index and its traits; nothing when the name is taken (or
  /// empty, or there is no factory).
  std::optional<BarrierModel> add(const std::string& name, BarrierTraits traits,
                                  BarrierFactory build) {
    if (name.empty() || !build) return std::nullopt;
    std::lock_guard<std::mutex> lock(mutex_);
    for (const Entry& e : entries_)
      if (e.name == name) return std::nullopt;
    const BarrierModel model{static_cast<int>(entries_.size()), traits};
    entries_.push_back({name, model, std::move(build)});
    return model;
  }

  std::optional<BarrierModel> find(const std::string& name) const {
    std::lock_guard<std::mutex> lock(mutex_);
    for (const Entry& e : entries_)
      if (e.name == name) return e.model;
    return std::nullopt;
  }

  /// The entry of a handle the registry gave; nullptr for any other.
  const Entry* entry(BarrierModel model) const {
    if (model.index < 0 || model.index >= static_cast<int>(entries_.size())) return nullptr;
    const Entry& e = entries_[static_cast<std::size_t>(model.index)];
    return e.model == model ? &e : nullptr;
  }

  BarrierFactory factory(BarrierModel model) const {
    std::lock_guard<std::mutex> lock(mutex_);
    const Entry* e = entry(model);
    return e != nullptr ? e->build : BarrierFactory{};
  }

  std::string name(BarrierModel model) const {
    std::lock_guard<std::mutex> lock(mutex_);
    const Entry* e = entry(model);
    return e != nullptr ? e->name : "?";
  }

  std::vector<std::string> names() const {
    std::lock_guard<std::mutex> lock(mutex_);
    std::vector<std::string> out;
    out.reserve(entries_.size());
    for (const Entry& e : entries_) out.push_back(e.name);
    return out;
  }

 private:
  // A built-in: its row of model/names.hpp, at the index its handle names.
  void add_builtin(BarrierModel model, BarrierFactory build) {
    [[maybe_unused]] const std::optional<BarrierModel> added =
        add(name_of(model), model.traits, std::move(build));
    assert(added == model && "the built-ins are the first rows, in the order of model/names.hpp");
  }

  mutable std::mutex mutex_;
  std::vector<Entry> entries_;
};

Registry& registry() {
  static Registry r;
  return r;
}

}  // namespace

std::optional<BarrierModel> register_barrier_model(const std::string& name, BarrierTraits traits,
                                                   BarrierFactory build) {
  return registry().add(name, traits, std::move(build));
}

std::optional<BarrierModel> find_barrier_model(const std::string& name) {
  return registry().find(name);
}

std::string barrier_model_name(BarrierModel model) { return registry().name(model); }

std::vector<std::string> barrier_model_names() { return registry().names(); }

std::string barrier_model_names_list() {
  std::string out;
  for (const std::string& n : barrier_model_names()) out += (out.empty() ? "" : " | ") + n;
  return out;
}

BarrierFactory detail::barrier_factory(BarrierModel model) { return registry().factory(model); }

}  // namespace stringnet::physics
