#pragma once
// Random C2GAP instances shared by the assignment tests and benchmarks: a straight Open-StringNet
// line of defenders and swarm centres scattered ahead of it (the C20 Fig. 2 set-up: random swarm
// sizes summing to N_a = N_d, each at least 3 attackers as C20 §IV-B assumes).
#include <algorithm>
#include <cstdint>
#include <numeric>
#include <random>
#include <stdexcept>
#include <vector>

#include "stringnet/controllers/c2gap.hpp"
#include "stringnet/model/random.hpp"

namespace stringnet::bench {

using stringnet::uniform01;  // model/random.hpp: the same numbers on every platform
/// Uniform integer in [0, n), n > 0 (rejection sampling: unbiased, platform independent).
inline std::uint64_t uniform_below(std::mt19937_64& rng, std::uint64_t n) {
  const std::uint64_t limit = ~std::uint64_t{0} - (~std::uint64_t{0} % n);
  std::uint64_t x;
  do {
    x = rng();
  } while (x >= limit);
  return x % n;
}

/// Random sizes n_1..n_K ≥ min_size summing to total (uniform over such compositions).
inline std::vector<int> random_sizes(int total, int num_swarms, int min_size,
                                     std::mt19937_64& rng) {
  const int extra = total - min_size * num_swarms;
  if (num_swarms < 1 || extra < 0)
    throw std::invalid_argument("random_sizes: total < K · min_size");
  // Stars and bars: K − 1 bars among extra + K − 1 slots.
  const int slots = extra + num_swarms - 1;
  std::vector<int> idx(static_cast<std::size_t>(slots));
  std::iota(idx.begin(), idx.end(), 0);
  for (int i = 0; i < num_swarms - 1; ++i)  // partial Fisher–Yates: the first K − 1 are the bars
    std::swap(idx[static_cast<std::size_t>(i)],
              idx[static_cast<std::size_t>(i) +
                  uniform_below(rng, static_cast<std::uint64_t>(slots - i))]);
  std::vector<int> bars(idx.begin(), idx.begin() + (num_swarms - 1));
  std::sort(bars.begin(), bars.end());
  std::vector<int> sizes;
  int prev = -1;
  for (int b : bars) {
    sizes.push_back(min_size + (b - prev - 1));
    prev = b;
  }
  sizes.push_back(min_size + (slots - prev - 1));
  return sizes;
}

/// N_d defenders on the line y = 0 at spacing `spacing` (0.95 R̄_s with R̄_s = 10 m), centred on
/// x = 0, and K swarm centres uniform in x ∈ [−spread·L, spread·L], y ∈ [0.2 L, 1.2 L] (L the
/// half length of the line), with random sizes ≥ min_size summing to N_d.
inline AssignmentProblem random_instance(int num_defenders, int num_swarms, std::uint64_t seed,
                                         int min_size = 3, double spread = 1.2,
                                         double spacing = 9.5) {
  std::mt19937_64 rng(seed);
  AssignmentProblem p;
  const double half = 0.5 * (num_defenders - 1) * spacing;
  for (int j = 0; j < num_defenders; ++j) p.defenders.push_back({j * spacing - half, 0.0});
  const double l = std::max(half, spacing);
  for (int size : random_sizes(num_defenders, num_swarms, min_size, rng)) {
    AssignmentProblem::Swarm s;
    s.center = {spread * (2.0 * uniform01(rng) - 1.0) * l, (0.2 + uniform01(rng)) * l};
    s.size = size;
    p.swarms.push_back(s);
  }
  return p;
}

}  // namespace stringnet::bench
