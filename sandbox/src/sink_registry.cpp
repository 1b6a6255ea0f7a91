// The one place where the built-in output sinks are registered by name (sink_registry.hpp).
#include "stringnet/sandbox/sink_registry.hpp"

#include <algorithm>

#include "stringnet/model/named_registry.hpp"
#include "stringnet/sandbox/input_error.hpp"
#include "stringnet/sandbox/recorder.hpp"
#include "stringnet/sandbox/simulation.hpp"

#include "frame_output.hpp"
#include "progress_line.hpp"
#include "summary_collector.hpp"

namespace stringnet {
namespace {

constexpr const char* kRecorder = "recorder";

/// Progress on stderr: simulated time of t_max, percent, elapsed and ETA (progress_line.hpp).
class Progress final : public RunObserver {
 public:
  explicit Progress(const Scenario& sc) : line_(sc.name, "s", sc.t_max, 0.1) {}
  void tick(const Simulation& sim) override {
    const RunFigures& f = sim.figures();
    line_.update(sim.time(), "herded " + std::to_string(f.herded) + "/" +
                                 std::to_string(sim.scenario().num_attackers()) + "  breached " +
                                 std::to_string(f.breached));
  }
  void end(const Simulation& /*sim*/, RunRecord& /*record*/) override {
    line_.finish();  // `stringnet run` prints the outcome line
  }

 private:
  ProgressLine line_;
};

using Registry = NamedRegistry<OutputSinkFactory>;

Registry::Entries builtins() {
  Registry::Entries out;
  out.emplace_back("summary", [](const SinkContext& /*c*/) -> std::unique_ptr<RunObserver> {
    return std::make_unique<SummaryCollector>();
  });
  out.emplace_back("progress", [](const SinkContext& c) -> std::unique_ptr<RunObserver> {
    return std::make_unique<Progress>(c.scenario);
  });
  out.emplace_back("frames", [](const SinkContext& c) -> std::unique_ptr<RunObserver> {
    if (c.dir.empty()) return nullptr;
    const RunOptions& o = c.options;
    return std::make_unique<FrameOutput>(c.dir, c.scenario, o.width, o.height, o.fps, o.quiet);
  });
  out.emplace_back(kRecorder, [](const SinkContext& c) -> std::unique_ptr<RunObserver> {
    if (c.dir.empty()) return nullptr;
    return std::make_unique<Recorder>(c.dir, c.doc, c.scenario.log_every, c.options.log_files);
  });
  return out;
}

Registry& registry() {
  static Registry r(builtins());
  return r;
}

}  // namespace

bool register_output_sink(const std::string& name, OutputSinkFactory make) {
  return registry().add(name, std::move(make)).has_value();
}

void check_output_sink(const std::string& name, const std::string& file, const std::string& field) {
  if (!registry().find(name))
    throw InputError(
        file, field,
        "unknown output sink \"" + name + "\" (expected " + registry().names_list() + ")");
}

std::unique_ptr<RunObserver> make_output_sink(const std::string& name, const SinkContext& context) {
  check_output_sink(name, "run options", "sinks");
  return registry().find(name)(context);
}

std::vector<std::string> output_sink_names() { return registry().names(); }

std::string output_sink_names_list() { return registry().names_list(); }

std::vector<std::string> run_sink_names(const RunOptions& options) {
  const bool files = !options.out_dir.empty();
  std::vector<std::string> names{"summary"};
  if (!options.quiet) names.emplace_back("progress");
  if (files && options.render) names.emplace_back("frames");
  bool recorder = files;
  for (const std::string& name : options.sinks) {
    check_output_sink(name, "run options", "sinks");
    if (name == kRecorder)
      recorder = true;
    else if (std::find(names.begin(), names.end(), name) == names.end())
      names.push_back(name);
  }
  if (recorder) names.emplace_back(kRecorder);
  return names;
}

}  // namespace stringnet
