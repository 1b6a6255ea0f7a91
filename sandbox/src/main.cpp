// stringnet: the command line (docs/cli.md). Exit status: 0 done, 1 internal error,
// 2 bad input (a message naming the file, the field and the problem).
#include <exception>
#include <iostream>

#include <CLI/CLI.hpp>

#include "stringnet/sandbox/cli.hpp"
#include "stringnet/sandbox/input_error.hpp"

// A function-try-block: what escapes the registration of the subcommands is an internal error too.
int main(int argc, char** argv) try {
  CLI::App app{"stringnet: a Box2D sandbox for multi-swarm StringNet herding"};
  app.set_version_flag("--version", std::string("stringnet ") + STRINGNET_VERSION);
  app.require_subcommand(1);
  int status = 0;
  for (int i = 0; i < argc; ++i)
    stringnet::cli::invocation() += (i ? " " : "") + std::string(i ? argv[i] : "stringnet");
  stringnet::cli::register_run(app, status);
  stringnet::cli::register_validate(app, status);
  stringnet::cli::register_cluster(app, status);
  stringnet::cli::register_assign(app, status);
  stringnet::cli::register_sweep(app, status);
  stringnet::cli::register_generate(app, status);
  stringnet::cli::register_render(app, status);
  stringnet::cli::register_compare(app, status);
  stringnet::cli::register_doctor(app, status);
  stringnet::cli::register_plot(app, status);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    // Unknown flags, missing arguments, unreadable files: bad input.
    std::cerr << "stringnet: " << e.what() << "\n(see stringnet --help)\n";
    return 2;
  } catch (const stringnet::InputError& e) {
    std::cerr << "stringnet: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "stringnet: internal error: " << e.what() << "\n";
    return 1;
  }
  return status;
} catch (const std::exception& e) {
  std::cerr << "stringnet: internal error: " << e.what() << "\n";
  return 1;
}
