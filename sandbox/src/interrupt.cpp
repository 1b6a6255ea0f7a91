#include "stringnet/sandbox/interrupt.hpp"

#include <csignal>

namespace stringnet {

namespace {

volatile std::sig_atomic_t received = 0;

void record_signal(int sig) { received = sig; }

}  // namespace

void install_interrupt_handlers() {
  struct sigaction sa {};
  sa.sa_handler = record_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESETHAND;
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

int interrupt_signal() { return received; }

}  // namespace stringnet
