#pragma once
// The `stringnet` command line (SPEC "The command line"). Each subcommand registers itself on
// the CLI11 app; its callback stores the exit status (0 ok, 1 internal error, 2 bad input).
#include <CLI/CLI.hpp>

#include <string>

namespace stringnet::cli {

/// The command line of this process, as typed (set by main; written into run manifests).
std::string& invocation();

void register_run(CLI::App& app, int& status);
void register_validate(CLI::App& app, int& status);
void register_cluster(CLI::App& app, int& status);
void register_assign(CLI::App& app, int& status);
void register_sweep(CLI::App& app, int& status);
void register_generate(CLI::App& app, int& status);
void register_render(CLI::App& app, int& status);

}  // namespace stringnet::cli
