// Command-line values shared by the subcommands (sandbox/cli_parse.hpp).
#include "stringnet/sandbox/cli_parse.hpp"

#include <charconv>
#include <cmath>
#include <string>

#include "stringnet/controllers/parallel_for.hpp"
#include "stringnet/sandbox/input_error.hpp"

namespace stringnet::cli {

std::uint64_t parse_seed(const std::string& text, const std::string& option) {
  std::uint64_t seed = 0;
  const char* end = text.data() + text.size();
  // from_chars takes no sign and no blank; it reports a value beyond 2^64−1 as out of range.
  const auto [at, ec] = std::from_chars(text.data(), end, seed);
  if (text.empty() || ec != std::errc() || at != end)
    throw InputError("command line", option,
                     "must be an integer in 0..18446744073709551615, got \"" + text + "\"");
  return seed;
}

int parse_threads(const std::string& text, const std::string& option) {
  int threads = 0;
  const char* end = text.data() + text.size();
  const auto [at, ec] = std::from_chars(text.data(), end, threads);
  if (text.empty() || text.front() == '-' || ec != std::errc() || at != end ||
      !ParallelFor::accepts(threads))
    throw InputError("command line", option,
                     "must be an integer in 1.." + std::to_string(ParallelFor::kMaxThreads) +
                         ", got \"" + text + "\"");
  return threads;
}

CLI::Validator finite_positive() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        double v = 0.0;
        const char* end = text.data() + text.size();
        const auto [at, ec] = std::from_chars(text.data(), end, v);
        if (ec != std::errc() || at != end || !std::isfinite(v) || !(v > 0.0))
          return "must be a finite number > 0, got \"" + text + "\"";
        return {};
      },
      "FINITE>0");
}

}  // namespace stringnet::cli
