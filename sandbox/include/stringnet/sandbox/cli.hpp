#pragma once
// The `stringnet` command line (docs/cli.md). Each subcommand registers itself on
// the CLI11 app; its callback stores the exit status (0 ok, 1 internal error, 2 bad input).
#include <CLI/CLI.hpp>

#include <nlohmann/json.hpp>
#include <optional>
#include <string>

namespace stringnet::cli {

/// `--video-speed X` and `--view follow|fixed|groups` (run and render), into `speed` and `view`
/// (none: the scenario's).
void add_video_options(CLI::App& sub, std::optional<double>& speed,
                       std::optional<std::string>& view);
/// Writes the options given into the scenario document's render block; true when one was given.
bool apply_video_options(nlohmann::json& doc, const std::optional<double>& speed,
                         const std::optional<std::string>& view);

/// The command line of this process, as typed (set by main; written into run manifests).
std::string& invocation();

void register_run(CLI::App& app, int& status);
void register_validate(CLI::App& app, int& status);
void register_cluster(CLI::App& app, int& status);
void register_assign(CLI::App& app, int& status);
void register_sweep(CLI::App& app, int& status);
void register_generate(CLI::App& app, int& status);
void register_render(CLI::App& app, int& status);
void register_compare(CLI::App& app, int& status);
void register_doctor(CLI::App& app, int& status);
void register_plot(CLI::App& app, int& status);

}  // namespace stringnet::cli
