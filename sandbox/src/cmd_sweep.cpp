// `stringnet generate`, `stringnet sweep` and `stringnet sweep merge` (docs/evaluation.md).
// Every run is a child process: this executable (/proc/self/exe) `run INPUT --out DIR --quiet`
// (with each `--sink NAME` given), whose summary.json and events.jsonl make its row of
// results.csv. A child that crashes or aborts becomes an `error` row; SIGINT stops the sweep with
// the rows done.
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <sstream>

#include "program.hpp"
#include "progress_line.hpp"
#include "stringnet/model/phase.hpp"
#include "stringnet/sandbox/cli.hpp"
#include "stringnet/sandbox/family.hpp"
#include "stringnet/sandbox/feasibility.hpp"
#include "stringnet/sandbox/input_error.hpp"
#include "stringnet/sandbox/input_file.hpp"
#include "stringnet/sandbox/recorder.hpp"
#include "stringnet/sandbox/scenario_file.hpp"
#include "stringnet/sandbox/sink_registry.hpp"
#include "stringnet/sandbox/sweep.hpp"

namespace stringnet::cli {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using sweep::Row;

volatile std::sig_atomic_t g_interrupted = 0;
void on_sigint(int) { g_interrupted = 1; }

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string fixed(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

// ------------------------------------------------------------------------------ one run's row

/// The time [s] of the first breach in a run's events.jsonl (0 when there is none).
double first_breach(const std::string& events_path) {
  std::ifstream in(events_path);
  std::string line;
  while (std::getline(in, line)) {
    if (line.find("\"breach\"") == std::string::npos) continue;
    const json e = json::parse(line, nullptr, false);
    if (!e.is_discarded() && e.value("type", "") == "breach") return e.value("t", 0.0);
  }
  return 0.0;
}

/// The phase behind a breach at t_b (docs/evaluation.md "Breach phase"): the whole team's, the
/// earliest phase any defender group was in at t_b on summary.json's phase_timeline. A team whose
/// groups are all done has herded its swarms: the breach is put on herding. (An attacker carries no
/// phase of its own: trajectory.csv leaves its phase column empty.)
std::string breach_phase(const json& summary, double t_b) {
  Phase earliest = Phase::done;
  const json timeline = summary.value("phase_timeline", json::object());
  for (const auto& [group, marks] : timeline.items()) {
    std::optional<Phase> at;
    for (const json& m : marks)
      if (m.value("t", 0.0) <= t_b + 1e-9) at = parse_phase(m.value("phase", ""));
    if (at && *at < earliest) earliest = *at;
  }
  return phase_name(earliest == Phase::done ? Phase::herding : earliest);
}

/// A number of summary.json as text; empty when absent or null (JSON has no inf: a critical ratio
/// of two discs at the same point is written as null).
std::string number_text(const json& object, const char* key, int digits) {
  const auto it = object.find(key);
  return it != object.end() && it->is_number() ? fixed(it->get<double>(), digits) : "";
}

/// Whether a run kept every invariant the project asks of a herding run (the same bounds
/// as tools/check_run.py): no string crossed; every critical distance ratio Δ below 1 (no two
/// agents in contact; a null ratio is two discs at one point); no agent above 1.02 v̄ (a 2 %
/// margin for the speed bound v̄ = sqrt(ū/C_D) in contact, docs/method.md "Speed bounds in
/// contact"); no string chord above 1.01 R̄_s (the solver's slack on the distance joint's limit).
bool invariants_kept(const json& s) {
  constexpr double kSpeedMargin = 1.02, kStringMargin = 1.01;
  if (s.value("string_crossings", 0) != 0 || s.value("nonfinite_states", 0) != 0) return false;
  const auto all_below = [&s](const char* key, double bound, bool inclusive) {
    const auto it = s.find(key);
    if (it == s.end()) return true;
    return std::all_of(it->begin(), it->end(), [&](const json& ratio) {
      return ratio.is_number() &&
             (inclusive ? ratio.get<double>() <= bound : ratio.get<double>() < bound);
    });
  };
  if (!all_below("critical_ratios", 1.0, false) ||
      !all_below("max_speed_ratio", kSpeedMargin, true))
    return false;
  const double limit = s.value("string_limit", 0.0);
  return limit <= 0.0 || s.value("max_string_length", 0.0) <= kStringMargin * limit;
}

/// The row of a finished child (figures from its summary.json).
Row row_of_run(const std::string& run_dir, const json& s) {
  Row r;
  const json& att = s.at("attackers");
  const std::string outcome = s.value("outcome", "");
  r["outcome"] = outcome;
  r["herded"] = std::to_string(att.value("herded", 0));
  r["breached"] = std::to_string(att.value("breached", 0));
  r["captured"] = std::to_string(att.value("captured", 0));
  r["crossings"] = std::to_string(s.value("string_crossings", 0));
  r["t_end"] = fixed(s.value("sim_time_s", 0.0), 3);
  const json splits = s.value("splits", json::array());
  r["t_first_identification"] = splits.empty() ? "" : fixed(splits[0].value("t", 0.0), 3);
  int nets = 0;  // groups whose net closed (reached herding)
  const json timeline = s.value("phase_timeline", json::object());
  for (const auto& [group, marks] : timeline.items())
    for (const json& m : marks) nets += m.value("phase", "") == "herding";
  r["nets"] = std::to_string(nets);
  r["max_string_length"] = number_text(s, "max_string_length", 3);
  r["string_breaks"] = std::to_string(s.value("string_breaks", 0));
  double peak = 0.0;  // the largest over the strings [N]
  for (const json& p : s.value("peak_tension", json::array()))
    peak = std::max(peak, p.value("tension", 0.0));
  r["peak_tension"] = fixed(peak, 3);
  const json cr = s.value("critical_ratios", json::object());
  r["ratio_dd"] = number_text(cr, "defender_defender", 4);
  r["ratio_da"] = number_text(cr, "defender_attacker", 4);
  r["ratio_aa"] = number_text(cr, "attacker_attacker", 4);
  const json speed = s.value("max_speed_ratio", json::object());
  r["speed_ratio_a"] = number_text(speed, "attacker", 4);
  r["speed_ratio_d"] = number_text(speed, "defender", 4);
  r["invariants"] = invariants_kept(s) ? "1" : "0";
  // Cause: invariant first, then the breach's phase, a crossing, the timeout; empty when herded.
  std::string cause;
  if (s.value("nonfinite_states", 0) > 0) {
    cause = "invariant";
  } else if (outcome == "breached") {
    cause = "breach_" + breach_phase(s, first_breach(run_dir + "/events.jsonl"));
  } else if (outcome != "herded" && s.value("string_crossings", 0) > 0) {
    cause = "crossing";
  } else if (outcome == "timeout") {
    cause = "timeout";
  }
  r["cause"] = cause;
  return r;
}

Row error_row(const std::string& message) {
  Row r;
  for (const std::string& c : sweep::metric_columns()) r[c] = "";
  r["outcome"] = "error";
  r["cause"] = "error: " + message;
  for (const char* c : {"herded", "breached", "captured", "crossings", "nets"}) r[c] = "0";
  r["t_end"] = "0";
  return r;
}

std::string last_line(const std::string& path) {
  std::ifstream in(path);
  std::string line, last;
  while (std::getline(in, line))
    if (!line.empty()) last = line;
  if (last.size() > 200) last = last.substr(0, 200);
  return last;
}

// ------------------------------------------------------------------------------------ the jobs

struct Job {
  std::size_t index = 0;  // position in the full (unsharded) row order
  std::uint64_t seed = 0;
  std::vector<std::pair<std::string, std::string>> settings;
  json doc;           // the scenario document of the run
  Scenario scenario;  // doc, validated
};

struct Child {
  pid_t pid = -1;
  const Job* job = nullptr;
  std::string dir;
  std::chrono::steady_clock::time_point start;
};

/// Starts the run of `job` in `dir` (its input.json, stderr.txt and the run's outputs), with the
/// output sinks `sinks` added (`run --sink`). Without `full_logs` only the first and the last
/// state are logged (a row reads none of them).
pid_t launch(const Job& job, const std::string& dir, bool full_logs,
             const std::vector<std::string>& sinks) {
  fs::create_directories(dir);
  const std::string input = dir + "/input.json", err = dir + "/stderr.txt";
  const std::string log_every = full_logs ? std::to_string(job.doc["time"]["log_every"].get<int>())
                                          : std::string("1000000000");
  {
    std::ofstream f(input);
    f << job.doc.dump(1) << "\n";
  }
  // `--sink frames` renders (and contradicts --no-render, which keeps the scenario's own
  // render.enabled from rendering every run).
  const bool frames = std::find(sinks.begin(), sinks.end(), "frames") != sinks.end();
  std::vector<std::string> args{"stringnet", "run", input, "--out", dir, "--quiet"};
  if (!frames) args.emplace_back("--no-render");
  args.insert(args.end(), {"--log-every", log_every});
  for (const std::string& name : sinks) args.insert(args.end(), {"--sink", name});
  std::vector<char*> argv;
  argv.reserve(args.size() + 1);
  for (std::string& arg : args) argv.push_back(arg.data());
  argv.push_back(nullptr);
  const pid_t pid = fork();
  if (pid != 0) return pid;
  // Child: its own process group (a terminal's Ctrl-C reaches the sweep only), stderr to a file.
  setpgid(0, 0);
  const int fd = open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  const int null = open("/dev/null", O_WRONLY);
  if (fd >= 0) dup2(fd, 2);
  if (null >= 0) dup2(null, 1);
  execv("/proc/self/exe", argv.data());
  std::fprintf(stderr, "exec /proc/self/exe failed: %s\n", std::strerror(errno));
  _exit(127);
}

Row collect(const Child& c, int status) {
  const std::string& run = c.dir;
  if (WIFSIGNALED(status)) {
    const int sig = WTERMSIG(status);
    const std::string tail = last_line(c.dir + "/stderr.txt");
    return error_row("killed by signal " + std::to_string(sig) + " (" + strsignal(sig) + ")" +
                     (tail.empty() ? "" : ": " + tail));
  }
  if (WEXITSTATUS(status) != 0)
    return error_row("exit status " + std::to_string(WEXITSTATUS(status)) + ": " +
                     last_line(c.dir + "/stderr.txt"));
  const json s = json::parse(read_text(run + "/summary.json"), nullptr, false);
  if (s.is_discarded() || !s.contains("attackers")) return error_row("no summary.json");
  try {
    return row_of_run(run, s);
  } catch (const json::exception& e) {  // an unexpected summary never stops the sweep
    return error_row(std::string("unreadable summary.json: ") + e.what());
  }
}

// --------------------------------------------------------------------------------- outputs

std::vector<std::string> header_of(const std::vector<std::string>& keys) {
  std::vector<std::string> h{"seed"};
  h.insert(h.end(), keys.begin(), keys.end());
  for (const std::string& c : sweep::metric_columns()) h.push_back(c);
  return h;
}

/// summary.json (and summary.png by tools/plot_sweep.py) from DIR/results.csv and DIR/sweep.json.
void write_summary(const std::string& dir) {
  const json meta = read_json_file(dir + "/sweep.json");
  const auto [header, rows] = sweep::read_csv(read_text(dir + "/results.csv"), dir);
  const std::vector<std::string> keys = meta.at("keys").get<std::vector<std::string>>();
  const json summary =
      sweep::summarize(rows, keys, meta.value("compare", ""),
                       {{"name", meta.at("name")}, {"family", meta.at("family")}, {"keys", keys}});
  write_file_atomic(dir + "/summary.json", summary.dump(2) + "\n");
  const std::string script = cli::tool_script("plot_sweep.py").string();
  const cli::ProgramResult plot = cli::run_program({cli::kDebianPython, script, dir}, false);
  if (!plot.started || plot.status != 0)
    std::fprintf(stderr, "sweep: no summary.png (%s %s failed)\n", cli::kDebianPython,
                 script.c_str());
}

// ------------------------------------------------------------------------------------ commands

struct SweepArgs {
  std::string scenario, family, seeds, out, shard, compare;
  int jobs = 1;
  std::vector<std::string> sets;
  std::vector<std::string> sinks;  // output sinks added to every run (with --keep-runs)
  bool resume = false, keep_runs = false;
};

/// `--shard I/N` as (I, N); (0, 1) when not given.
std::pair<int, int> parse_shard(const std::string& text) {
  if (text.empty()) return {0, 1};
  const auto slash = text.find('/');
  try {
    if (slash == std::string::npos) throw std::invalid_argument("no /");
    std::size_t p1 = 0, p2 = 0;
    const int shard = std::stoi(text.substr(0, slash), &p1);
    const int shards = std::stoi(text.substr(slash + 1), &p2);
    if (p1 != slash || p2 != text.size() - slash - 1 || shards < 1 || shard < 0 || shard >= shards)
      throw std::invalid_argument("range");
    return {shard, shards};
  } catch (const std::exception&) {
    throw InputError("command line", "--shard",
                     "must be I/N with 0 <= I < N, got \"" + text + "\"");
  }
}

/// The swept axes: every --set, then --compare (two values) as the last axis.
std::vector<sweep::Axis> sweep_axes(const SweepArgs& a) {
  std::vector<std::string> sets = a.sets;
  if (!a.compare.empty()) {
    const auto axes = sweep::parse_axes({a.compare});
    if (axes.front().values.size() != 2)
      throw InputError("command line", "--compare", "must be key=v1,v2 (two values)");
    sets.push_back(a.compare);
  }
  return sweep::parse_axes(sets);
}

/// Every row of a sweep, its documents validated before anything runs.
struct SweepPlan {
  std::string name, source;
  std::optional<std::string> family;  // the family's name, for a family sweep
  std::vector<Job> jobs;              // this shard's rows
  std::size_t rows_total = 0;         // the rows of every shard
  bool random_input = false;          // whether the seeds change the runs
};

SweepPlan plan_sweep(const SweepArgs& a, const std::vector<sweep::Axis>& axes,
                     const std::vector<std::uint64_t>& seeds, std::pair<int, int> shard) {
  SweepPlan plan;
  std::optional<Family> family;
  json base_doc;
  if (!a.family.empty()) {
    family = load_family_file(a.family);
    plan.name = family->name;
    plan.family = family->name;
  } else {
    auto [scenario, doc] = load_scenario_document(a.scenario);
    base_doc = std::move(doc);
    plan.name = scenario.name;
  }
  plan.source = family ? a.family : a.scenario;
  plan.random_input = family.has_value();  // a scenario is random only through position_jitter
  for (const auto& combo : sweep::combinations(axes))
    for (std::uint64_t seed : seeds) {
      Job j;
      j.index = plan.rows_total++;
      j.seed = seed;
      j.settings = combo;
      j.doc = family ? generate_scenario(*family, static_cast<std::uint64_t>(seed)) : base_doc;
      j.doc["seed"] = seed;
      for (const auto& [k, v] : combo)
        apply_override(j.doc, std::string(k).append("=").append(v), plan.source);
      j.scenario = scenario_from_json(j.doc, plan.source);
      plan.random_input = plan.random_input || j.scenario.attackers.position_jitter > 0 ||
                          j.scenario.defenders.position_jitter > 0;
      if (sweep::in_shard(j.index, shard.first, shard.second)) plan.jobs.push_back(std::move(j));
    }
  return plan;
}

/// Starts results.csv: with --resume keeps its complete rows and returns their keys; else an
/// empty file with the header.
std::set<std::string> start_results(const std::string& csv_path,
                                    const std::vector<std::string>& header,
                                    const std::vector<std::string>& keys, bool resume) {
  std::set<std::string> done_keys;
  if (!resume || !fs::exists(csv_path)) {
    write_file_atomic(csv_path, sweep::csv_line(header) + "\n");
    return done_keys;
  }
  const auto [old_header, rows] = sweep::read_csv(read_text(csv_path), csv_path);
  if (old_header != header)
    throw InputError(csv_path, "header",
                     "does not match this sweep's columns (other --set keys?): cannot resume");
  for (const Row& r : rows) done_keys.insert(sweep::row_key(r, keys));
  // Rewrite the complete rows only (drops a line cut short by an interrupted write).
  std::string text = sweep::csv_line(header) + "\n";
  for (const Row& r : rows) text += sweep::csv_row(header, r) + "\n";
  write_file_atomic(csv_path, text);
  return done_keys;
}

/// A job's key columns (seed and swept settings), as in its row.
Row key_row(const Job& j) {
  Row r;
  r["seed"] = std::to_string(j.seed);
  for (const auto& [k, v] : j.settings) r[k] = v;
  return r;
}

/// SIGINT and SIGTERM set g_interrupted while it lives; the old handlers come back after.
class InterruptGuard {
 public:
  InterruptGuard() {
    struct sigaction sa {};
    sa.sa_handler = on_sigint;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, &old_int_);
    sigaction(SIGTERM, &sa, &old_term_);
    g_interrupted = 0;
  }
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;
  ~InterruptGuard() {
    sigaction(SIGINT, &old_int_, nullptr);
    sigaction(SIGTERM, &old_term_, nullptr);
  }

 private:
  struct sigaction old_int_ {};
  struct sigaction old_term_ {};
};

struct RunTally {
  std::size_t finished = 0;
  int errors = 0;
  bool interrupted = false;
};

/// The row of a finished child: its figures, its keys, feasibility and wall time.
Row finish_row(const Child& c, int status) {
  Row r = collect(c, status);
  for (const auto& [k, v] : key_row(*c.job)) r[k] = v;
  r["feasible"] = feasibility(c.job->scenario).feasible ? "1" : "0";
  r["wall_s"] =
      fixed(std::chrono::duration<double>(std::chrono::steady_clock::now() - c.start).count(), 3);
  return r;
}

/// Runs `todo` as child processes, `a.jobs` at a time, appending each finished row to `csv`
/// (flushed); on SIGINT/SIGTERM stops the children still running (their rows are not written).
RunTally run_jobs(const std::vector<const Job*>& todo, const SweepArgs& a,
                  const std::vector<std::string>& header, std::FILE* csv) {
  const InterruptGuard guard;
  RunTally tally;
  ProgressLine progress("sweep", "runs", static_cast<double>(todo.size()), 0.0);
  const auto t_start = std::chrono::steady_clock::now();
  std::map<pid_t, Child> running;
  std::size_t next = 0;
  const std::size_t parallel = static_cast<std::size_t>(std::max(1, a.jobs));
  const std::string work = a.out + "/runs";
  while (!g_interrupted && (next < todo.size() || !running.empty())) {
    while (!g_interrupted && next < todo.size() && running.size() < parallel) {
      const Job& j = *todo[next++];
      Child c;
      c.job = &j;
      c.dir = work + "/" + std::to_string(j.index) + "_seed" + std::to_string(j.seed);
      c.start = std::chrono::steady_clock::now();
      c.pid = launch(j, c.dir, a.keep_runs, a.sinks);
      if (c.pid < 0) throw std::runtime_error("fork failed");
      setpgid(c.pid, c.pid);  // as the child does: no race with kill(-pid) below
      running[c.pid] = c;
    }
    int status = 0;
    const pid_t pid = waitpid(-1, &status, 0);
    if (pid < 0) continue;  // EINTR: the loop condition sees the interrupt
    const auto it = running.find(pid);
    if (it == running.end()) continue;
    const Child c = it->second;
    running.erase(it);
    Row r = finish_row(c, status);
    tally.errors += r["outcome"] == "error";
    std::fputs((sweep::csv_row(header, r) + "\n").c_str(), csv);
    std::fflush(csv);
    if (!a.keep_runs) fs::remove_all(c.dir);
    std::string what = "seed " + r["seed"];
    for (const auto& [k, v] : c.job->settings) what.append(" ").append(k).append("=").append(v);
    const double minutes =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count() / 60.0;
    ++tally.finished;
    char rate[32];
    std::snprintf(rate, sizeof rate, "%.1f runs/min",
                  minutes > 0 ? static_cast<double>(tally.finished) / minutes : 0.0);
    progress.update(static_cast<double>(tally.finished),
                    std::string(rate) + "  last: " + what + " " + r["outcome"] +
                        (r["cause"].empty() ? "" : " (" + r["cause"] + ")"));
  }
  tally.interrupted = g_interrupted;
  if (tally.interrupted) {
    // Stop the children still running; their rows are not written (--resume runs them).
    for (const auto& [pid, c] : running) kill(-pid, SIGTERM);  // the child's process group
    for (const auto& [pid, c] : running) {
      int status = 0;
      waitpid(pid, &status, 0);
      fs::remove_all(c.dir);
    }
  }
  progress.finish();
  std::error_code ec;
  if (!a.keep_runs) fs::remove(work, ec);  // only when empty
  return tally;
}

int do_sweep(const SweepArgs& a, const std::string& command_line) {
  if (a.scenario.empty() == a.family.empty())
    throw InputError("command line", "sweep", "give a SCENARIO or --family FAMILY (one of them)");
  for (const std::string& name : a.sinks) check_output_sink(name, "command line", "--sink");
  if (!a.sinks.empty() && !a.keep_runs)
    throw InputError("command line", "--sink",
                     "a sink writes into each run's folder, which only --keep-runs keeps");
  const std::vector<std::uint64_t> seeds = sweep::parse_seeds(a.seeds);
  const std::pair<int, int> shard = parse_shard(a.shard);
  const std::vector<sweep::Axis> axes = sweep_axes(a);
  std::vector<std::string> keys;
  keys.reserve(axes.size());
  for (const auto& ax : axes) keys.push_back(ax.key);
  const SweepPlan plan = plan_sweep(a, axes, seeds, shard);
  if (!plan.random_input && seeds.size() > 1)
    std::fprintf(stderr,
                 "sweep: warning: %s has no random input (no position_jitter; its split plan is "
                 "fixed): every seed gives the same run\n",
                 plan.source.c_str());

  // results.csv: the rows done (with --resume) are kept; the others run.
  fs::create_directories(a.out);
  const std::string csv_path = a.out + "/results.csv";
  const std::vector<std::string> header = header_of(keys);
  const std::set<std::string> done_keys = start_results(csv_path, header, keys, a.resume);
  const json meta = {{"name", plan.name},
                     {"family", plan.family ? json(*plan.family) : json(nullptr)},
                     {"source", plan.source},
                     {"keys", keys},
                     {"compare", a.compare},
                     {"seeds", a.seeds},
                     {"rows_total", plan.rows_total},
                     {"shard", a.shard.empty() ? json(nullptr) : json(a.shard)},
                     {"command_line", command_line}};
  write_file_atomic(a.out + "/sweep.json", meta.dump(2) + "\n");
  std::vector<const Job*> todo;
  for (const Job& j : plan.jobs)
    if (!done_keys.count(sweep::row_key(key_row(j), keys))) todo.push_back(&j);
  if (a.resume)
    std::fprintf(stderr, "sweep: %zu of %zu rows done, %zu to run\n",
                 plan.jobs.size() - todo.size(), plan.jobs.size(), todo.size());

  std::FILE* csv = std::fopen(csv_path.c_str(), "a");
  if (!csv) throw InputError(csv_path, "", "cannot open for writing");
  const RunTally tally = run_jobs(todo, a, header, csv);
  std::fclose(csv);
  write_summary(a.out);
  std::fprintf(stderr, "sweep: %s%zu runs (%d errors) -> %s/results.csv, summary.json\n",
               tally.interrupted ? "interrupted after " : "", tally.finished, tally.errors,
               a.out.c_str());
  if (tally.interrupted) return 130;
  return tally.errors ? 1 : 0;
}

int do_merge(const std::vector<std::string>& dirs, const std::string& out) {
  json meta;
  std::vector<std::string> header;
  std::vector<Row> rows;
  std::set<std::string> seen;
  for (const std::string& d : dirs) {
    const json m = read_json_file(d + "/sweep.json");
    const auto [h, r] = sweep::read_csv(read_text(d + "/results.csv"), d + "/results.csv");
    if (meta.is_null()) {
      meta = m;
      header = h;
    } else if (h != header || m.at("keys") != meta.at("keys") || m.at("name") != meta.at("name") ||
               m.at("compare") != meta.at("compare")) {
      throw InputError(d, "sweep.json", "is not a shard of the same sweep as " + dirs.front());
    }
    const std::vector<std::string> keys = m.at("keys").get<std::vector<std::string>>();
    for (const Row& row : r)
      if (seen.insert(sweep::row_key(row, keys)).second) rows.push_back(row);
  }
  fs::create_directories(out);
  std::string text = sweep::csv_line(header) + "\n";
  for (const Row& r : rows) text += sweep::csv_row(header, r) + "\n";
  write_file_atomic(out + "/results.csv", text);
  meta["shard"] = nullptr;
  meta["merged_from"] = dirs;
  write_file_atomic(out + "/sweep.json", meta.dump(2) + "\n");
  write_summary(out);
  std::fprintf(stderr, "sweep merge: %zu rows from %zu folders -> %s\n", rows.size(), dirs.size(),
               out.c_str());
  return 0;
}

int do_generate(const std::string& family_path, const std::string& seeds_text,
                const std::string& out) {
  const Family family = load_family_file(family_path);
  const std::vector<std::uint64_t> seeds = sweep::parse_seeds(seeds_text);
  fs::create_directories(out);
  for (std::uint64_t seed : seeds) {
    const json doc = generate_scenario(family, static_cast<std::uint64_t>(seed));
    const std::string path = out + "/" + doc.at("name").get<std::string>() + ".json";
    scenario_from_json(doc, path);  // each member valid
    write_file_atomic(path, doc.dump(2) + "\n");
  }
  std::fprintf(stderr, "generate: %zu scenarios of %s -> %s\n", seeds.size(), family.name.c_str(),
               out.c_str());
  return 0;
}

}  // namespace

void register_sweep(CLI::App& app, int& status) {
  auto a = std::make_shared<SweepArgs>();
  CLI::App* sub = app.add_subcommand(
      "sweep", "Run a scenario or a family over seeds (and settings): results.csv, summary.json");
  sub->add_option("scenario", a->scenario, "Scenario file (JSON)")->check(CLI::ExistingFile);
  sub->add_option("--family", a->family, "Family file (JSON) instead of a scenario")
      ->check(CLI::ExistingFile);
  sub->add_option("--seeds", a->seeds, "Seeds: A..B, A,B,C or a mixture");
  sub->add_option("--jobs", a->jobs, "Runs at a time")->check(CLI::PositiveNumber);
  sub->add_option("--set", a->sets, "key=v1[,v2...]: every combination is swept (repeatable)");
  sub->add_option("--compare", a->compare,
                  "key=v1,v2: both values on the same seeds, with the paired difference");
  sub->add_option("--shard", a->shard, "I/N: run only the rows k with k mod N = I");
  sub->add_flag("--resume", a->resume, "Run only the rows missing from DIR/results.csv");
  sub->add_flag("--keep-runs", a->keep_runs, "Keep each run's outputs under DIR/runs/");
  sub->add_option("--sink", a->sinks,
                  "One more output sink for every run (run --sink; with --keep-runs): " +
                      output_sink_names_list() + " (repeatable)");
  sub->add_option("--out", a->out, "Output folder");
  sub->require_subcommand(0, 1);

  auto dirs = std::make_shared<std::vector<std::string>>();
  auto merged = std::make_shared<std::string>();
  CLI::App* merge = sub->add_subcommand("merge", "Merge shard folders into one sweep");
  merge->add_option("dirs", *dirs, "Shard folders")->required()->check(CLI::ExistingDirectory);
  merge->add_option("--out", *merged, "Output folder")->required();
  merge->callback([dirs, merged, &status] { status = do_merge(*dirs, *merged); });
  sub->callback([a, merge, &status] {
    if (merge->parsed()) return;
    if (a->seeds.empty()) throw InputError("command line", "--seeds", "is required");
    if (a->out.empty()) throw InputError("command line", "--out", "is required");
    status = do_sweep(*a, invocation());
  });
}

void register_generate(CLI::App& app, int& status) {
  auto family = std::make_shared<std::string>();
  auto seeds = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  CLI::App* sub =
      app.add_subcommand("generate", "Write the scenarios of a family, one file per seed");
  sub->add_option("family", *family, "Family file (JSON)")->required()->check(CLI::ExistingFile);
  sub->add_option("--seeds", *seeds, "Seeds: A..B, A,B,C or a mixture")->required();
  sub->add_option("--out", *out, "Output folder")->required();
  sub->callback([family, seeds, out, &status] { status = do_generate(*family, *seeds, *out); });
}

}  // namespace stringnet::cli
