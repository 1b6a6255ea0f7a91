#pragma once
// A name → factory table, safe to use from several threads (sweeps build controllers and solvers
// on worker threads): the registries of controllers, of assignment solvers, of output sinks
// (sandbox/sink_registry.hpp) and of barrier models (physics/barrier_model.hpp). Rows are never
// removed, so a row's index names it for the life of the program.
#include <cstddef>
#include <mutex>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace stringnet {

template <class Factory>
class NamedRegistry {
 public:
  using Entries = std::vector<std::pair<std::string, Factory>>;
  /// The built-in entries.
  explicit NamedRegistry(Entries builtins) : entries_(std::move(builtins)) {}

  /// The new row's index; nothing (and nothing changed) when the name is taken.
  std::optional<std::size_t> add(const std::string& name, Factory make) {
    std::lock_guard<std::mutex> lock(mutex_);
    for (const auto& e : entries_)
      if (e.first == name) return std::nullopt;
    entries_.emplace_back(name, std::move(make));
    return entries_.size() - 1;
  }
  /// The index of the row named `name`; nothing when unknown.
  std::optional<std::size_t> index_of(const std::string& name) const {
    std::lock_guard<std::mutex> lock(mutex_);
    for (std::size_t i = 0; i < entries_.size(); ++i)
      if (entries_[i].first == name) return i;
    return std::nullopt;
  }
  /// Row `i` (its name and factory); nothing beyond the last row.
  std::optional<typename Entries::value_type> at(std::size_t i) const {
    std::lock_guard<std::mutex> lock(mutex_);
    if (i >= entries_.size()) return std::nullopt;
    return entries_[i];
  }
  /// The factory registered under `name`; an empty one when unknown.
  Factory find(const std::string& name) const {
    std::lock_guard<std::mutex> lock(mutex_);
    for (const auto& e : entries_)
      if (e.first == name) return e.second;
    return {};
  }
  /// The names in the order registered.
  std::vector<std::string> names() const {
    std::lock_guard<std::mutex> lock(mutex_);
    std::vector<std::string> out;
    for (const auto& e : entries_) out.push_back(e.first);
    return out;
  }
  /// "a | b | c", for messages and help texts.
  std::string names_list() const {
    std::string out;
    for (const std::string& n : names()) out += (out.empty() ? "" : " | ") + n;
    return out;
  }

 private:
  mutable std::mutex mutex_;
  Entries entries_;
};

}  // namespace stringnet
