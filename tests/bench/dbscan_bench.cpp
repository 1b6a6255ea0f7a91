// DBSCAN benchmark on a clustered data set: n points in the unit square, 90% in
// 50 Gaussian blobs (σ = 0.01) and 10% uniform noise, ε = 0.5·√(20/(πn)), m_pts = 5. Times the
// position-only run (φ = 0) and the 4-D run (each blob with its own velocity, φ = 0.1), and writes
// the points and labels for the scikit-learn comparison (dbscan_sklearn.py).
//
//   dbscan_bench --n 100000 [--repeats 5] [--seed 1] [--out DIR]
// prints one JSON line: n, eps, min_pts, clusters, noise, core, ms and ms_4d (the fastest of the
// repeats, in thread CPU time), clusters_4d, max_rss_kb; writes DIR/points_<n>.f64 (x, y as
// little-endian doubles), DIR/labels_<n>.i32 and DIR/core_<n>.u8.
#include <sys/resource.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <iostream>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "stringnet/controllers/dbscan.hpp"
#include "stringnet/model/random.hpp"

using namespace stringnet;

namespace {

constexpr double kPhi = 0.1;  // φ of the 4-D run

/// The data set (file comment); velocities (for the 4-D run): per blob a random velocity (σ = 1)
/// plus a jitter whose metric share √φ·|Δv| is about 0.3 ε, uniform-noise points a random velocity
/// (σ = 1).
std::vector<ClusterPoint> make_points(std::size_t n, double eps, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  constexpr int kBlobs = 50;
  std::vector<ClusterPoint> centers(kBlobs);
  for (auto& c : centers) {
    c.r = {uniform01(rng), uniform01(rng)};
    c.v = {normal01(rng), normal01(rng)};
  }
  std::vector<ClusterPoint> pts(n);
  const std::size_t clustered = n * 9 / 10;
  const double jitter = 0.3 * eps / std::sqrt(2.0 * kPhi);
  for (std::size_t i = 0; i < n; ++i) {
    auto& p = pts[i];
    if (i < clustered) {
      const auto& c = centers[i % kBlobs];
      p.r = {c.r.x + 0.01 * normal01(rng), c.r.y + 0.01 * normal01(rng)};
      p.v = {c.v.x + jitter * normal01(rng), c.v.y + jitter * normal01(rng)};
    } else {
      p.r = {uniform01(rng), uniform01(rng)};
      p.v = {normal01(rng), normal01(rng)};
    }
  }
  // Interleave blob and noise points (a fixed shuffle), so no index order favours the grid.
  for (std::size_t i = n; i > 1; --i) std::swap(pts[i - 1], pts[rng() % i]);
  return pts;
}

/// Thread CPU time [ms]: the machine is shared, so wall time would count other jobs' work.
double cpu_ms() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return 1e3 * static_cast<double>(ts.tv_sec) + 1e-6 * static_cast<double>(ts.tv_nsec);
}

/// The fastest of `repeats` runs, in thread CPU time.
double min_ms(const std::vector<ClusterPoint>& pts, const DbscanParams& prm, int repeats,
              ClusterResult& result) {
  double best = 1e300;
  for (int r = 0; r < repeats; ++r) {
    const double t0 = cpu_ms();
    result = dbscan(pts, prm);
    best = std::min(best, cpu_ms() - t0);
  }
  return best;
}

}  // namespace

int main(int argc, char** argv) {
  std::size_t n = 100000;
  int repeats = 5;
  std::uint64_t seed = 1;
  std::string out_dir;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (i + 1 < argc && a == "--n")
      n = static_cast<std::size_t>(std::stod(argv[++i]));
    else if (i + 1 < argc && a == "--repeats")
      repeats = std::stoi(argv[++i]);
    else if (i + 1 < argc && a == "--seed")
      seed = std::stoull(argv[++i]);
    else if (i + 1 < argc && a == "--out")
      out_dir = argv[++i];
    else {
      std::cerr << "usage: dbscan_bench --n N [--repeats R] [--seed S] [--out DIR]\n";
      return a == "--help" ? 0 : 2;
    }
  }
  // ε = 0.5·√(20/(πn)): about 10² neighbours per point in the blob cores.
  const double eps = 0.5 * std::sqrt(20.0 / (std::numbers::pi * static_cast<double>(n)));
  const auto pts = make_points(n, eps, seed);
  const DbscanParams prm{eps, 5, 0.0};
  ClusterResult r2, r4;
  const double ms = min_ms(pts, prm, repeats, r2);
  const double ms4 = min_ms(pts, DbscanParams{eps, 5, kPhi}, repeats, r4);
  const auto noise = std::count(r2.label.begin(), r2.label.end(), -1);
  const auto core = std::count(r2.core.begin(), r2.core.end(), true);
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  std::printf(
      "{\"n\": %zu, \"eps\": %.17g, \"min_pts\": 5, \"clusters\": %d, \"noise\": %td, \"core\": "
      "%td, "
      "\"ms\": %.4f, \"ms_4d\": %.4f, \"clusters_4d\": %d, \"max_rss_kb\": %ld}\n",
      n, eps, r2.num_clusters, noise, core, ms, ms4, r4.num_clusters, usage.ru_maxrss);
  if (!out_dir.empty()) {
    std::ofstream pf(out_dir + "/points_" + std::to_string(n) + ".f64", std::ios::binary);
    for (const auto& p : pts) {
      pf.write(reinterpret_cast<const char*>(&p.r.x), sizeof(double));
      pf.write(reinterpret_cast<const char*>(&p.r.y), sizeof(double));
    }
    std::ofstream lf(out_dir + "/labels_" + std::to_string(n) + ".i32", std::ios::binary);
    for (int l : r2.label) {
      const std::int32_t v = l;
      lf.write(reinterpret_cast<const char*>(&v), sizeof v);
    }
    std::ofstream cf(out_dir + "/core_" + std::to_string(n) + ".u8", std::ios::binary);
    for (bool c : r2.core) cf.put(c ? 1 : 0);
    if (!pf || !lf || !cf) {
      std::cerr << "dbscan_bench: cannot write to " << out_dir << "\n";
      return 1;
    }
  }
  return 0;
}
