// `stringnet cluster --input POINTS.csv --eps E --min-pts M [--phi P] [--stats]`
// (docs/cli.md): DBSCAN [C20 §IV-A] on a CSV of points.
//
// POINTS.csv: a header `x,y` or `x,y,vx,vy`, then one point per line; blank lines are skipped.
// Prints the CSV `index,label,core` on stdout (label −1 = noise, core 0/1); with --stats,
// {"points": n, "clusters": k, "cluster_ms": t, "noise": m, "core": c} on stderr.
// Bad input (unreadable file, bad header, a row with the wrong number of fields, a field that is
// not a finite number, ε ≤ 0, m_pts < 1, φ < 0) gives a message naming the file, the line or the
// option and the problem, and exit status 2.
#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "stringnet/controllers/dbscan.hpp"
#include "stringnet/sandbox/cli.hpp"
#include "stringnet/sandbox/cli_inputs.hpp"
#include "stringnet/sandbox/input_error.hpp"
#include "stringnet/sandbox/input_file.hpp"

namespace stringnet::cli {
namespace {

std::string number(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r'))
    s.remove_suffix(1);
  return s;
}

std::vector<std::string_view> split_fields(std::string_view line) {
  std::vector<std::string_view> out;
  for (std::size_t start = 0;;) {
    const std::size_t comma = line.find(',', start);
    out.push_back(
        trim(line.substr(start, comma == std::string_view::npos ? comma : comma - start)));
    if (comma == std::string_view::npos) return out;
    start = comma + 1;
  }
}

}  // namespace

std::vector<ClusterPoint> parse_points_csv(const std::string& csv, const std::string& path) {
  std::istringstream in(csv);
  std::string line;
  if (!std::getline(in, line))
    throw InputError(path, "line 1", "is empty (expected the header x,y or x,y,vx,vy)");
  std::vector<std::string> header;  // copied: `line` is reused for the rows
  for (std::string_view f : split_fields(trim(line))) header.emplace_back(f);
  const bool two = header == std::vector<std::string>{"x", "y"};
  const bool four = header == std::vector<std::string>{"x", "y", "vx", "vy"};
  if (!two && !four)
    throw InputError(path, "line 1",
                     "header is \"" + std::string(trim(line)) + "\", expected x,y or x,y,vx,vy");
  std::vector<ClusterPoint> points;
  for (long long line_no = 2; std::getline(in, line); ++line_no) {
    const std::string_view text = trim(line);
    if (text.empty()) continue;
    const std::vector<std::string_view> fields = split_fields(text);
    const std::string where = "line " + std::to_string(line_no);
    if (fields.size() != header.size())
      throw InputError(path, where,
                       "has " + std::to_string(fields.size()) + " fields, expected " +
                           std::to_string(header.size()));
    double v[4] = {0.0, 0.0, 0.0, 0.0};
    for (std::size_t f = 0; f < fields.size(); ++f) {
      const std::string_view s = fields[f];
      // from_chars takes no leading '+'; accept one in front of a digit or '.'.
      const std::string_view digits =
          s.size() > 1 && s[0] == '+' && s[1] != '-' && s[1] != '+' ? s.substr(1) : s;
      const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), v[f]);
      if (ec == std::errc::result_out_of_range)
        throw InputError(path, where + ", column " + header[f],
                         "is out of range: \"" + std::string(s) + "\"");
      if (s.empty() || ec != std::errc() || end != digits.data() + digits.size())
        throw InputError(path, where + ", column " + header[f],
                         "is not a number: \"" + std::string(s) + "\"");
      if (!std::isfinite(v[f]))
        throw InputError(path, where + ", column " + header[f],
                         "is not finite: \"" + std::string(s) + "\"");
    }
    points.push_back({{v[0], v[1]}, {v[2], v[3]}});
  }
  return points;
}

namespace {

struct ClusterArgs {
  std::string input;
  double eps = 0.0;
  int min_pts = 0;
  double phi = 0.0;
  bool stats = false;
};

int do_cluster(const ClusterArgs& a) {
  try {
    if (!(a.eps > 0.0) || !std::isfinite(a.eps * a.eps))
      throw InputError("command line", "--eps",
                       "must be a positive finite number, got " + number(a.eps));
    if (a.min_pts < 1)
      throw InputError("command line", "--min-pts",
                       "must be at least 1, got " + std::to_string(a.min_pts));
    if (!(a.phi >= 0.0) || !std::isfinite(a.phi))
      throw InputError("command line", "--phi",
                       "must be a finite number >= 0, got " + number(a.phi));
    const std::vector<ClusterPoint> points = parse_points_csv(read_input_file(a.input), a.input);
    const auto t0 = std::chrono::steady_clock::now();
    const ClusterResult r = dbscan(points, DbscanParams{a.eps, a.min_pts, a.phi});
    const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    std::string out = "index,label,core\n";
    out.reserve(out.size() + points.size() * 12);
    for (std::size_t i = 0; i < points.size(); ++i) {
      out += std::to_string(i);
      out += ',';
      out += std::to_string(r.label[i]);
      out += r.core[i] ? ",1\n" : ",0\n";
    }
    std::fwrite(out.data(), 1, out.size(), stdout);
    std::fflush(stdout);
    if (a.stats) {
      const nlohmann::ordered_json stats = {
          {"points", points.size()},
          {"clusters", r.num_clusters},
          {"cluster_ms", ms},
          {"noise", std::count(r.label.begin(), r.label.end(), -1)},
          {"core", std::count(r.core.begin(), r.core.end(), true)}};
      std::cerr << stats.dump() << "\n";
    }
    return 0;
  } catch (const InputError& e) {
    std::cerr << "stringnet cluster: " << e.what() << "\n";
    return 2;
  }
}

}  // namespace

void register_cluster(CLI::App& app, int& status) {
  CLI::App* sub = app.add_subcommand(
      "cluster", "DBSCAN on a CSV of points (x,y[,vx,vy]); prints index,label,core");
  auto args = std::make_shared<ClusterArgs>();
  sub->add_option("--input", args->input, "POINTS.csv: header x,y or x,y,vx,vy, one point per line")
      ->required();
  sub->add_option("--eps", args->eps,
                  "neighbourhood radius ε (a point's neighbours are within d <= ε)")
      ->required();
  sub->add_option("--min-pts", args->min_pts,
                  "m_pts: neighbours (itself included) that make a core point")
      ->required();
  sub->add_option("--phi", args->phi, "velocity weight φ in d² = Δr·Δr + φ Δv·Δv (default 0)");
  sub->add_flag("--stats", args->stats,
                "print {\"points\",\"clusters\",\"cluster_ms\",...} as JSON on stderr");
  sub->callback([args, &status] { status = do_cluster(*args); });
}

}  // namespace stringnet::cli
