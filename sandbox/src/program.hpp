#pragma once
// Other programs the CLI runs (doctor, plot): Debian's own python3 and the plot script, and one
// way to run a program and read what it printed.
#include <filesystem>
#include <string>
#include <vector>

namespace stringnet::cli {

/// Debian's python3 (with python3-matplotlib), never the first python3 on PATH: another one
/// (pyenv, a virtualenv) may come first and lack matplotlib.
inline constexpr const char* kDebianPython = "/usr/bin/python3";

/// A script of tools/ (plot_run.py, plot_sweep.py): the installed copy
/// (<prefix>/share/stringnet/NAME beside <prefix>/bin/stringnet) when there is one, else the
/// source tree's.
std::filesystem::path tool_script(const std::string& name);

struct ProgramResult {
  bool started = false;  // false: the program could not be started (not found, not executable)
  int status = -1;       // exit status; -1 when killed by a signal
  std::string output;    // stdout and stderr, when captured
};

/// Runs argv[0] (a path, or a name looked up on PATH) with stdin from /dev/null and waits.
/// With `capture`, stdout and stderr are read into `output`; else they go to ours.
ProgramResult run_program(const std::vector<std::string>& argv, bool capture);

}  // namespace stringnet::cli
