#include "stringnet/sandbox/sweep.hpp"

#include "stringnet/sandbox/cli_parse.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>

#include "stringnet/sandbox/input_error.hpp"

namespace stringnet::sweep {
namespace {

constexpr double kZ95 = 1.959963984540054;  // two-sided 95 % normal quantile

[[noreturn]] void bad_seeds(const std::string& text, const std::string& why) {
  throw InputError(
      "command line", "--seeds",
      why + " (expected A..B, A,B,C or a mixture such as 1..5,9; got \"" + text + "\")");
}

/// One seed of a --seeds list: an exact 64-bit integer (cli::parse_seed, as `run --seed`).
std::uint64_t parse_seed(const std::string& text) { return cli::parse_seed(text, "--seeds"); }

/// Splits at commas that are not inside brackets or braces.
std::vector<std::string> split_top_level(const std::string& text) {
  std::vector<std::string> out{""};
  int depth = 0;
  for (char c : text) {
    if (c == '[' || c == '{') ++depth;
    if (c == ']' || c == '}') --depth;
    if (c == ',' && depth == 0)
      out.emplace_back();
    else
      out.back() += c;
  }
  return out;
}

bool is_true(const Row& r, const char* column) {
  const auto it = r.find(column);
  return it != r.end() && it->second == "1";
}

nlohmann::json interval_json(std::pair<double, double> ci) { return {ci.first, ci.second}; }

/// The statistics of one set of rows (a combination, or all).
nlohmann::json statistics(const std::vector<const Row*>& rows) {
  int herded = 0, feasible = 0, herded_feasible = 0, herded_kept = 0, errors = 0;
  std::map<std::string, int> causes;
  std::vector<double> t_end;
  for (const Row* r : rows) {
    const bool h = r->at("outcome") == "herded", f = is_true(*r, "feasible");
    herded += h;
    feasible += f;
    herded_feasible += h && f;
    herded_kept += h && is_true(*r, "invariants");
    const std::string& cause = r->at("cause");
    if (!cause.empty()) ++causes[cause.starts_with("error") ? "error" : cause];
    if (r->at("outcome") == "error")
      ++errors;
    else
      t_end.push_back(std::stod(r->at("t_end")));
  }
  const int n = static_cast<int>(rows.size());
  nlohmann::json s;
  s["runs"] = n;
  s["herded"] = herded;
  s["herded_share"] = n ? static_cast<double>(herded) / n : 0.0;
  s["herded_ci95"] = interval_json(wilson_interval(herded, n));
  s["feasible_runs"] = feasible;
  s["feasible_share"] = n ? static_cast<double>(feasible) / n : 0.0;
  s["herded_feasible"] = herded_feasible;
  s["herded_share_feasible"] = feasible ? static_cast<double>(herded_feasible) / feasible : 0.0;
  s["herded_ci95_feasible"] = interval_json(wilson_interval(herded_feasible, feasible));
  s["herded_with_invariants"] = herded_kept;
  s["herded_with_invariants_share"] = n ? static_cast<double>(herded_kept) / n : 0.0;
  s["herded_with_invariants_ci95"] = interval_json(wilson_interval(herded_kept, n));
  s["causes"] = causes;
  s["errors"] = errors;
  if (t_end.empty())
    s["t_end"] = nullptr;
  else
    s["t_end"] = {{"median", percentile(t_end, 0.5)},
                  {"p10", percentile(t_end, 0.1)},
                  {"p90", percentile(t_end, 0.9)}};
  return s;
}

}  // namespace

std::vector<std::uint64_t> parse_seeds(const std::string& text) {
  std::vector<std::uint64_t> seeds;
  std::set<std::uint64_t> seen;
  for (const std::string& item : split_top_level(text)) {
    const auto dots = item.find("..");
    std::uint64_t a = 0, b = 0;
    if (dots == std::string::npos) {
      a = b = parse_seed(item);
    } else {
      a = parse_seed(item.substr(0, dots));
      b = parse_seed(item.substr(dots + 2));
      if (b < a) bad_seeds(text, "the range " + item + " is empty (A > B)");
    }
    if (b - a > 10000000) bad_seeds(text, "the range " + item + " has more than 10^7 seeds");
    for (std::uint64_t s = a;; ++s) {  // up to b included, without overflow at 2^64 − 1
      if (!seen.insert(s).second) bad_seeds(text, "seed " + std::to_string(s) + " appears twice");
      seeds.push_back(s);
      if (s == b) break;
    }
  }
  return seeds;
}

std::vector<Axis> parse_axes(const std::vector<std::string>& sets) {
  std::vector<Axis> axes;
  for (const std::string& s : sets) {
    const auto eq = s.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == s.size())
      throw InputError("command line", "--set", "must be key=v1[,v2...], got \"" + s + "\"");
    const std::string key = s.substr(0, eq);
    auto it = std::find_if(axes.begin(), axes.end(), [&](const Axis& a) { return a.key == key; });
    if (it == axes.end()) it = axes.insert(axes.end(), Axis{key, {}});
    for (const std::string& v : split_top_level(s.substr(eq + 1))) {
      if (v.empty()) throw InputError("command line", "--set " + key, "has an empty value");
      if (std::find(it->values.begin(), it->values.end(), v) != it->values.end())
        throw InputError("command line", "--set " + key, "value \"" + v + "\" appears twice");
      it->values.push_back(v);
    }
  }
  return axes;
}

std::vector<std::vector<std::pair<std::string, std::string>>> combinations(
    const std::vector<Axis>& axes) {
  std::vector<std::vector<std::pair<std::string, std::string>>> combos{{}};
  for (const Axis& axis : axes) {
    std::vector<std::vector<std::pair<std::string, std::string>>> next;
    for (const auto& c : combos)
      for (const std::string& v : axis.values) {
        auto d = c;
        d.emplace_back(axis.key, v);
        next.push_back(std::move(d));
      }
    combos = std::move(next);
  }
  return combos;
}

const std::vector<std::string>& metric_columns() {
  static const std::vector<std::string> columns = {"feasible",
                                                   "outcome",
                                                   "cause",
                                                   "herded",
                                                   "breached",
                                                   "captured",
                                                   "crossings",
                                                   "t_end",
                                                   "t_first_identification",
                                                   "nets",
                                                   "max_string_length",
                                                   "string_breaks",
                                                   "peak_tension",
                                                   "ratio_dd",
                                                   "ratio_da",
                                                   "ratio_aa",
                                                   "speed_ratio_a",
                                                   "speed_ratio_d",
                                                   "invariants",
                                                   "wall_s"};
  return columns;
}

std::string row_key(const Row& row, const std::vector<std::string>& keys) {
  std::string k = row.at("seed");
  for (const std::string& key : keys) k += "\x1f" + row.at(key);
  return k;
}

bool in_shard(std::size_t k, int shard, int shards) {
  return static_cast<int>(k % static_cast<std::size_t>(shards)) == shard;
}

std::string csv_line(const std::vector<std::string>& fields) {
  std::string line;
  for (std::size_t i = 0; i < fields.size(); ++i) {
    const std::string& f = fields[i];
    if (i) line += ',';
    if (f.find_first_of(",\"\n") == std::string::npos) {
      line += f;
      continue;
    }
    line += '"';
    for (char c : f) {
      if (c == '"') line += '"';
      line += c == '\n' ? ' ' : c;
    }
    line += '"';
  }
  return line;
}

std::string csv_row(const std::vector<std::string>& header, const Row& row) {
  std::vector<std::string> fields;
  for (const std::string& c : header) fields.push_back(row.at(c));
  return csv_line(fields);
}

std::pair<std::vector<std::string>, std::vector<Row>> read_csv(const std::string& text,
                                                               const std::string& file) {
  std::vector<std::vector<std::string>> lines;
  std::vector<std::string> fields{""};
  bool quoted = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (quoted) {
      if (c == '"' && i + 1 < text.size() && text[i + 1] == '"') {
        fields.back() += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        fields.back() += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      fields.emplace_back();
    } else if (c == '\n') {
      lines.push_back(std::move(fields));
      fields = {""};
    } else {
      fields.back() += c;
    }
  }
  // A last line without its newline is a row cut short by an interrupted write: dropped.
  if (lines.empty()) throw InputError(file, "results.csv", "has no header line");
  const std::vector<std::string> header = lines.front();
  std::vector<Row> rows;
  for (std::size_t l = 1; l < lines.size(); ++l) {
    if (lines[l].size() != header.size())
      throw InputError(file, "results.csv line " + std::to_string(l + 1),
                       "has " + std::to_string(lines[l].size()) + " fields, the header " +
                           std::to_string(header.size()));
    Row r;
    for (std::size_t c = 0; c < header.size(); ++c) r[header[c]] = lines[l][c];
    rows.push_back(std::move(r));
  }
  return {header, rows};
}

std::pair<double, double> wilson_interval(int k, int n) {
  if (n <= 0) return {0.0, 1.0};
  const double p = static_cast<double>(k) / n, z2 = kZ95 * kZ95;
  const double centre = (p + z2 / (2.0 * n)) / (1.0 + z2 / n);
  const double half = kZ95 * std::sqrt(p * (1.0 - p) / n + z2 / (4.0 * n * n)) / (1.0 + z2 / n);
  // The limits are exactly 0 at k = 0 and 1 at k = n (rounding would leave a few ulps).
  return {k == 0 ? 0.0 : std::max(0.0, centre - half), k == n ? 1.0 : std::min(1.0, centre + half)};
}

std::pair<double, double> newcombe_paired_interval(const PairedTable& t) {
  const int n = t.n();
  if (n == 0) return {-1.0, 1.0};
  // Newcombe 1998 (paired) method 10: the Wilson limits of both marginal proportions, combined
  // with the correlation φ of the 2×2 table.
  const double p1 = static_cast<double>(t.a + t.b) / n, p2 = static_cast<double>(t.a + t.c) / n;
  const auto [l1, u1] = wilson_interval(t.a + t.b, n);
  const auto [l2, u2] = wilson_interval(t.a + t.c, n);
  const double denom = static_cast<double>(t.a + t.b) * (t.c + t.d) * (t.a + t.c) * (t.b + t.d);
  const double phi = denom > 0 ? (static_cast<double>(t.a) * t.d - static_cast<double>(t.b) * t.c) /
                                     std::sqrt(denom)
                               : 0.0;
  const double theta = p2 - p1;
  // θ = p2 − p1: the lower limit pairs p2's lower and p1's upper distance.
  const double dl =
      (p2 - l2) * (p2 - l2) - 2.0 * phi * (p2 - l2) * (u1 - p1) + (u1 - p1) * (u1 - p1);
  const double du =
      (u2 - p2) * (u2 - p2) - 2.0 * phi * (u2 - p2) * (p1 - l1) + (p1 - l1) * (p1 - l1);
  return {std::max(-1.0, theta - std::sqrt(std::max(0.0, dl))),
          std::min(1.0, theta + std::sqrt(std::max(0.0, du)))};
}

double percentile(std::vector<double> values, double q) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const double h = q * static_cast<double>(values.size() - 1);
  const std::size_t lo = static_cast<std::size_t>(std::floor(h));
  const std::size_t hi = std::min(lo + 1, values.size() - 1);
  return values[lo] + (h - static_cast<double>(lo)) * (values[hi] - values[lo]);
}

nlohmann::json summarize(const std::vector<Row>& rows, const std::vector<std::string>& keys,
                         const std::string& compare, const nlohmann::json& meta) {
  nlohmann::json s = meta;
  // Combinations in the order of their ids "k1=v1;k2=v2;" (by_combo's order), whatever the
  // order of the rows.
  std::map<std::string, std::vector<const Row*>> by_combo;
  std::map<std::string, nlohmann::json> settings;
  for (const Row& r : rows) {
    std::string id;
    nlohmann::json set = nlohmann::json::object();
    for (const std::string& k : keys) {
      id += k + "=" + r.at(k) + ";";
      set[k] = r.at(k);
    }
    by_combo[id].push_back(&r);
    settings[id] = set;
  }
  s["combinations"] = nlohmann::json::array();
  for (const auto& [id, combo_rows] : by_combo) {
    nlohmann::json c = statistics(combo_rows);
    c["settings"] = settings[id];
    s["combinations"].push_back(c);
  }
  std::vector<const Row*> all;
  for (const Row& r : rows) all.push_back(&r);
  s["all"] = statistics(all);

  if (!compare.empty()) {
    // Pairs: rows equal in every other key and the seed, one with each compared value.
    const auto eq = compare.find('=');
    const std::string key = compare.substr(0, eq);
    const std::vector<std::string> values = parse_axes({compare}).front().values;
    std::map<std::string, std::pair<const Row*, const Row*>> pairs;
    for (const Row& r : rows) {
      std::string id = r.at("seed");
      for (const std::string& k : keys)
        if (k != key) id += ";" + k + "=" + r.at(k);
      if (r.at(key) == values[0]) pairs[id].first = &r;
      if (r.at(key) == values[1]) pairs[id].second = &r;
    }
    PairedTable t;
    for (const auto& [id, p] : pairs) {
      if (!p.first || !p.second) continue;
      const bool h1 = p.first->at("outcome") == "herded", h2 = p.second->at("outcome") == "herded";
      (h1 && h2 ? t.a : h1 ? t.b : h2 ? t.c : t.d) += 1;
    }
    const int n = t.n();
    nlohmann::json c;
    c["key"] = key;
    c["first"] = values[0];
    c["second"] = values[1];
    c["pairs"] = n;
    c["table"] = {
        {"both_herded", t.a}, {"only_first", t.b}, {"only_second", t.c}, {"neither", t.d}};
    c["herded_share_first"] = n ? static_cast<double>(t.a + t.b) / n : 0.0;
    c["herded_share_second"] = n ? static_cast<double>(t.a + t.c) / n : 0.0;
    c["difference"] = n ? static_cast<double>(t.c - t.b) / n : 0.0;
    c["difference_is"] = values[1] + " - " + values[0];
    c["difference_ci95"] = interval_json(newcombe_paired_interval(t));
    c["method"] =
        "Newcombe's hybrid score interval for paired proportions (Newcombe, Statistics in "
        "Medicine 17 (1998) 2635-2650, method 10)";
    s["comparison"] = c;
  }
  return s;
}

}  // namespace stringnet::sweep
