#pragma once
// Fading trails: the last N sampled positions of every agent (drawn oldest faintest).
#include <deque>
#include <vector>

#include "stringnet/model/snapshot.hpp"

namespace stringnet::render {

class Trails {
 public:
  /// Keeps up to `length` positions per agent, sampled at most every `min_interval_s`
  /// simulated seconds.
  explicit Trails(int length = 40, double min_interval_s = 0.5);

  /// Samples every agent of the snapshot (if min_interval_s has passed since the last sample;
  /// an earlier time than the last sample clears the trails, e.g. a rewound log).
  void push(const Snapshot& snapshot);
  /// The sampled positions of agent `id` of `team`, oldest first (empty when unknown).
  const std::deque<Vec2>& trail(Team team, int id) const;
  void clear();
  int length() const { return length_; }

 private:
  int length_;
  double min_interval_s_;
  bool has_sample_ = false;
  double last_t_ = 0.0;
  std::vector<std::deque<Vec2>> attackers_, defenders_;
};

}  // namespace stringnet::render
