#pragma once
// SIGINT and SIGTERM during `stringnet run`: the handlers only record the signal; the run loop
// (run_scenario) ends the tick it is in, the outputs close their files, summary.json says
// `interrupted` and the program exits 128 + the signal (130, 143). A second signal of the same
// kind kills at once (the handler is reset after the first).
namespace stringnet {

/// Installs the recording handlers for SIGINT and SIGTERM (without SA_RESTART).
void install_interrupt_handlers();

/// The signal received since the handlers were installed (SIGINT or SIGTERM); 0 when none.
int interrupt_signal();

}  // namespace stringnet
