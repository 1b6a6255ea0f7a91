// `stringnet compare A B [--channel-tolerance N] [--pixel-tolerance P] [--report DIR] [--jobs J]`
// (docs/cli.md): visual regression of two run folders (their frames/ trees) or two
// folders of PNG frames, frame by frame by relative path (render/frame_compare.hpp). A is the
// expected side, B the actual one. Prints one line per frame that is not the same and a summary;
// with --report, DIR/index.html shows expected, actual and diff side by side.
// Exit status: 0 same, 1 different (a frame beyond tolerance, or on one side only), 2 bad input
// (a missing folder, no PNG, an unreadable PNG, frames of different sizes, a bad option).
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>

#include "stringnet/render/frame_compare.hpp"
#include "stringnet/sandbox/cli.hpp"
#include "stringnet/sandbox/input_error.hpp"

namespace stringnet::cli {
namespace {

namespace fs = std::filesystem;
using render::FrameVerdict;

struct CompareArgs {
  std::string expected, actual, report;
  int channel = render::ImageTolerance{}.channel;
  double pixel_percent = 100.0 * render::ImageTolerance{}.pixel_share;
  int jobs = 0;
};

int do_compare(const CompareArgs& a) {
  try {
    if (a.channel < 0 || a.channel > 255)
      throw InputError("command line", "--channel-tolerance",
                       "must be in 0..255, got " + std::to_string(a.channel));
    if (!(a.pixel_percent >= 0.0 && a.pixel_percent <= 100.0))
      throw InputError("command line", "--pixel-tolerance",
                       "must be a percentage in 0..100, got " + std::to_string(a.pixel_percent));
    if (a.jobs < 0)
      throw InputError("command line", "--jobs", "must be >= 0, got " + std::to_string(a.jobs));
    render::FrameCompareOptions options;
    options.tolerance = {a.channel, a.pixel_percent / 100.0};
    options.threads = a.jobs;
    if (!a.report.empty()) {
      std::error_code ec;
      fs::create_directories(a.report, ec);
      if (ec || !fs::is_directory(a.report))
        throw InputError(a.report, "--report", "cannot be created: " + ec.message());
      options.report_dir = a.report;
    }
    const auto t0 = std::chrono::steady_clock::now();
    const render::FrameTreeComparison cmp = [&] {
      try {
        return render::compare_frame_trees(a.expected, a.actual, options);
      } catch (const std::invalid_argument& e) {
        throw InputError("compare", "", e.what());
      }
    }();
    const double wall_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    int identical = 0;
    for (const render::FrameResult& f : cmp.frames) {
      identical += f.identical_file;
      if (f.verdict == FrameVerdict::differs)
        std::printf("differs %s: %lld px (%.3f %%) beyond %d, max delta %d\n", f.name.c_str(),
                    static_cast<long long>(f.differing), 100.0 * f.differing_share, a.channel,
                    f.max_delta);
      else if (f.verdict == FrameVerdict::missing)
        std::printf("missing %s: only in %s\n", f.name.c_str(), cmp.expected_dir.c_str());
      else if (f.verdict == FrameVerdict::extra)
        std::printf("extra %s: only in %s\n", f.name.c_str(), cmp.actual_dir.c_str());
    }
    std::printf(
        "stringnet compare: %zu frames: %d same (%d byte-identical), %d differ, %d missing, %d "
        "extra; %.2f s\n",
        cmp.frames.size(), cmp.count(FrameVerdict::same), identical,
        cmp.count(FrameVerdict::differs), cmp.count(FrameVerdict::missing),
        cmp.count(FrameVerdict::extra), wall_s);
    if (!a.report.empty()) std::printf("report: %s\n", (fs::path(a.report) / "index.html").c_str());
    return cmp.same() ? 0 : 1;
  } catch (const InputError& e) {
    std::cerr << "stringnet compare: " << e.what() << "\n";
    return 2;
  }
}

}  // namespace

void register_compare(CLI::App& app, int& status) {
  auto args = std::make_shared<CompareArgs>();
  CLI::App* sub = app.add_subcommand(
      "compare",
      "Visual regression: compare two run folders (frames/) or two frame folders, frame by frame");
  sub->add_option("expected", args->expected, "A: the expected run folder or frame folder")
      ->required();
  sub->add_option("actual", args->actual, "B: the actual run folder or frame folder")->required();
  sub->add_option("--channel-tolerance", args->channel,
                  "a pixel differs when a channel is off by more than N (0..255)")
      ->capture_default_str();
  sub->add_option("--pixel-tolerance", args->pixel_percent,
                  "a frame differs when more than P % of its pixels differ")
      ->capture_default_str();
  sub->add_option("--report", args->report,
                  "write DIR/index.html with expected, actual and diff of each differing frame");
  sub->add_option("--jobs", args->jobs, "worker threads (default 0: one per hardware thread)");
  sub->callback([args, &status] { status = do_compare(*args); });
}

}  // namespace stringnet::cli
