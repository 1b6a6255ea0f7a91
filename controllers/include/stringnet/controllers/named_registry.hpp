#pragma once
// A name → factory table, safe to use from several threads (sweeps build controllers and solvers
// on worker threads): the registries of controllers, of assignment solvers and of output sinks
// (sandbox/sink_registry.hpp).
#include <mutex>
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

  /// False (and nothing changed) when the name is taken.
  bool add(const std::string& name, Factory make) {
    std::lock_guard<std::mutex> lock(mutex_);
    for (const auto& e : entries_)
      if (e.first == name) return false;
    entries_.emplace_back(name, std::move(make));
    return true;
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
