// compare_bench: `stringnet compare`'s engine (render/frame_compare.hpp) on a real run's frames.
//   1. byte-identical trees (the frames against themselves): files read and compared, no decode;
//   2. the worst case: the frames against copies re-encoded with libpng's defaults (the same
//      pixels, other bytes), so that every frame is decoded on both sides and compared pixel by
//      pixel; one frame in 100 also gets a 100 × 100 patch (1.1 % of a 1280 × 720 frame, beyond
//      the default 0.5 %), so those differ and, with the report, get their expected, actual and
//      diff images written;
// each with 1 and 2 worker threads. Usage: compare_bench RUN_OR_FRAMES_DIR [repeats=3] [--reuse]
// (--reuse: keep the re-encoded copy of an earlier run in build/bench-compare/)
// (e.g. the frames of `stringnet run assets/scenarios/paper_18v18.json --render --out DIR`).
// Prints one line per case: the minimum wall time and process CPU time (all threads) of the
// repeats; on a shared machine the CPU time divided by the threads is the steadier figure.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <string>

#include "stringnet/render/frame_compare.hpp"
#include "stringnet/render/png_io.hpp"

using namespace stringnet::render;
namespace fs = std::filesystem;

namespace {

/// Copies every PNG under `from` to `to`, re-encoded; every 100th frame gets a patch.
int reencode(const fs::path& from, const fs::path& to) {
  fs::remove_all(to);
  int n = 0, patched = 0;
  for (const fs::directory_entry& e : fs::recursive_directory_iterator(from)) {
    if (!e.is_regular_file() || e.path().extension() != ".png") continue;
    Image img = read_png(e.path());
    if (n++ % 100 == 0) {
      ++patched;
      for (int y = 100; y < std::min(200, img.height); ++y)
        for (int x = 100; x < std::min(200, img.width); ++x)
          img.row(y)[static_cast<std::ptrdiff_t>(x) * img.channels] ^= 0x80;
    }
    const fs::path out = to / e.path().lexically_relative(from);
    fs::create_directories(out.parent_path());
    write_png(out, img, PngOptions::libpng_defaults());
  }
  return patched;
}

/// CPU time of the whole process (all threads) [s].
double cpu_s() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

struct Timing {
  double wall_s = 1e300, cpu_s = 1e300;  // minimum over the repeats
};

Timing best_of(const fs::path& a, const fs::path& b, const FrameCompareOptions& opt, int repeats,
               FrameTreeComparison& last) {
  Timing best;
  for (int r = 0; r < repeats; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    const double c0 = cpu_s();
    last = compare_frame_trees(a, b, opt);
    best.cpu_s = std::min(best.cpu_s, cpu_s() - c0);
    best.wall_s = std::min(
        best.wall_s, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  return best;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: compare_bench RUN_OR_FRAMES_DIR [repeats=3]\n");
    return 2;
  }
  const fs::path frames = frames_root(argv[1]);
  const int repeats = argc > 2 ? std::atoi(argv[2]) : 3;
  const fs::path work = fs::path(STRINGNET_BINARY_DIR) / "bench-compare";
  const bool reuse = argc > 3 && std::string(argv[3]) == "--reuse";  // keep an earlier copy
  const int patched = reuse ? -1 : reencode(frames, work / "reencoded");
  std::printf("frames under %s; re-encoded copy %s\n", frames.c_str(),
              reuse ? "reused" : (std::to_string(patched) + " frames patched").c_str());
  std::fflush(stdout);
  for (const bool decode : {false, true}) {
    for (const int threads : {1, 2}) {
      for (const bool report : {false, true}) {
        if (!decode && report) continue;  // nothing differs: the report is one page
        FrameCompareOptions opt;
        opt.threads = threads;
        if (report) opt.report_dir = work / "report";
        FrameTreeComparison cmp;
        const Timing t = best_of(frames, decode ? work / "reencoded" : frames, opt, repeats, cmp);
        std::printf(
            "%-20s threads %d report %-3s: %zu frames, %d differ, wall %.2f s, CPU %.2f s "
            "(%.2f CPU ms/frame)\n",
            decode ? "decoded (re-encoded)" : "byte-identical", threads, report ? "yes" : "no",
            cmp.frames.size(), cmp.count(FrameVerdict::differs), t.wall_s, t.cpu_s,
            1e3 * t.cpu_s / double(cmp.frames.size()));
        std::fflush(stdout);
      }
    }
  }
  return 0;
}
