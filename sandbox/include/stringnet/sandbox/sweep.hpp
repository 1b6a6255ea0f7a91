#pragma once
// Sweeps (docs/evaluation.md): the seed lists, the combinations of --set values, one results.csv
// row per run, the statistics of summary.json (Wilson intervals, Newcombe's paired difference)
// and the shard/merge rules. The process side (children, progress, signals) is cmd_sweep.cpp.
#include <map>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

namespace stringnet::sweep {

/// "A..B", "A,B,C" and mixtures ("1..5,9,12..14") → the seeds in the order given. Throws
/// InputError("command line", "--seeds", ...) on anything else, on A > B and on repeats.
std::vector<std::uint64_t> parse_seeds(const std::string& text);

/// One swept key with its values, in the order given on the command line.
struct Axis {
  std::string key;
  std::vector<std::string> values;
};

/// `--set key=v1,v2` (and repeated `--set key=v`) → axes; a key given once with one value is an
/// axis of one value (an override, still its own column). Values are split at commas outside
/// brackets, so `--set safe_areas[0].center=[1,2]` stays one value.
std::vector<Axis> parse_axes(const std::vector<std::string>& sets);

/// Every combination of the axes' values (the first axis varies slowest): key → value.
std::vector<std::vector<std::pair<std::string, std::string>>> combinations(
    const std::vector<Axis>& axes);

/// The columns of results.csv after `seed` and the swept keys.
const std::vector<std::string>& metric_columns();

/// A row of results.csv: column → text.
using Row = std::map<std::string, std::string>;

/// The identity of a row: its swept-key values and its seed.
std::string row_key(const Row& row, const std::vector<std::string>& keys);

/// Shard I of N takes the rows whose position k in the full row order has k mod N = I.
bool in_shard(std::size_t k, int shard, int shards);

/// One CSV line (quoted where a field holds a comma or a quote), without the newline.
std::string csv_line(const std::vector<std::string>& fields);
/// The CSV line of `row`: its fields in the order of the `header` columns (each one present).
std::string csv_row(const std::vector<std::string>& header, const Row& row);
/// The rows of a results.csv text; throws InputError(file, "results.csv", ...) when malformed.
std::pair<std::vector<std::string>, std::vector<Row>> read_csv(const std::string& text,
                                                               const std::string& file);

/// Wilson score interval for k successes in n trials at z = 1.959964 (95 %); [0, 1] for n = 0.
std::pair<double, double> wilson_interval(int k, int n);

/// The paired 2×2 table: both herded (a), only the first (b), only the second (c), neither (d).
struct PairedTable {
  int a = 0, b = 0, c = 0, d = 0;
  int n() const { return a + b + c + d; }
};
/// Newcombe's hybrid score interval for the difference p2 − p1 of paired proportions (95 %), with
/// p1 = (a+b)/n, p2 = (a+c)/n [Newcombe, Stat. Med. 17 (1998) 2635–2650, method 10].
std::pair<double, double> newcombe_paired_interval(const PairedTable& t);

/// Percentile q ∈ [0, 1] by linear interpolation between order statistics (Hyndman–Fan type 7).
double percentile(std::vector<double> values, double q);

/// summary.json: per combination of the swept keys and over all rows; with `compare` (a swept
/// key with two values) the paired difference of herded shares. `meta` is copied in.
nlohmann::json summarize(const std::vector<Row>& rows, const std::vector<std::string>& keys,
                         const std::string& compare, const nlohmann::json& meta);

}  // namespace stringnet::sweep
