// Fuzz target: the PROBLEM.json parser of `stringnet assign`, with the limits of each solver.
#include <cstddef>
#include <cstdint>
#include <string>

#include "stringnet/sandbox/cli_inputs.hpp"
#include "stringnet/sandbox/input_error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  for (const stringnet::AssignmentSolverKind solver :
       {stringnet::AssignmentSolverKind::exact, stringnet::AssignmentSolverKind::milp,
        stringnet::AssignmentSolverKind::hierarchical}) {
    try {
      (void)stringnet::cli::parse_assignment_problem(text, "fuzz.json", solver);
    } catch (const stringnet::InputError&) {
    }
  }
  return 0;
}
