// Fuzz target: the POINTS.csv parser of `stringnet cluster`.
#include <cstddef>
#include <cstdint>
#include <string>

#include "stringnet/sandbox/cli_inputs.hpp"
#include "stringnet/sandbox/input_error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    (void)stringnet::cli::parse_points_csv(std::string(reinterpret_cast<const char*>(data), size),
                                           "fuzz.csv");
  } catch (const stringnet::InputError&) {
  }
  return 0;
}
