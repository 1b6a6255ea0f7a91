#pragma once
// Parsing of command-line values shared by the subcommands: seeds as exact 64-bit integers
// (never through a double), thread counts, and numbers that must be finite and positive.
#include <CLI/CLI.hpp>

#include <cstdint>
#include <string>

namespace stringnet::cli {

/// A seed written as decimal digits, 0..2^64−1 (docs/scenario-format.md `seed`). Throws
/// InputError("command line", option, ...) for a sign, a fraction, an exponent or a value beyond.
std::uint64_t parse_seed(const std::string& text, const std::string& option);

/// A thread count written as decimal digits, 1..ParallelFor::kMaxThreads (`run --threads`).
/// Throws InputError("command line", option, ...) for 0, a sign, a fraction or a value beyond.
int parse_threads(const std::string& text, const std::string& option);

/// A CLI11 check: the value is a finite number > 0 (rejects nan, inf, 0 and negatives).
CLI::Validator finite_positive();

}  // namespace stringnet::cli
