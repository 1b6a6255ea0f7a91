// `stringnet plot RUN_DIR [--out DIR]` (docs/cli.md): PNG plots of a finished run
// from its logs, drawn by tools/plot_run.py with matplotlib under Debian's own python3
// (program.hpp). The plots and their contents: docs/cli.md. Exit status: the script's, 0 done,
// 1 when python3 or matplotlib is missing, 2 for bad input (a missing or malformed log).
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

#include "program.hpp"
#include "stringnet/sandbox/cli.hpp"

namespace stringnet::cli {
namespace {

struct PlotArgs {
  std::string run_dir;
  std::string out;  // default RUN_DIR/plots
};

int do_plot(const PlotArgs& a) {
  const std::filesystem::path script = plot_script();
  if (!std::filesystem::exists(script)) {
    std::cerr << "stringnet plot: internal error: " << script.string() << " is missing\n";
    return 1;
  }
  const std::string out =
      a.out.empty() ? (std::filesystem::path(a.run_dir) / "plots").string() : a.out;
  const ProgramResult r = run_program({kDebianPython, script.string(), a.run_dir, out}, false);
  if (!r.started) {
    std::cerr << "stringnet plot: " << kDebianPython
              << " cannot be started (Debian: apt-get install python3 python3-matplotlib)\n";
    return 1;
  }
  return r.status == 0 || r.status == 2 ? r.status : 1;
}

}  // namespace

void register_plot(CLI::App& app, int& status) {
  auto args = std::make_shared<PlotArgs>();
  CLI::App* sub = app.add_subcommand(
      "plot",
      "PNG plots of a run: distances to P, string lengths, closest approaches, phases, map");
  sub->add_option("run_dir", args->run_dir, "Run folder (trajectory.csv, strings.csv, ...)")
      ->required();
  sub->add_option("--out", args->out, "Folder for the PNGs (default RUN_DIR/plots)");
  sub->callback([args, &status] { status = do_plot(*args); });
}

}  // namespace stringnet::cli
