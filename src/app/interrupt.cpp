#include "app/interrupt.hpp"

#include <csignal>

namespace hvisim {
namespace {

volatile std::sig_atomic_t g_signal = 0;

extern "C" void remember_signal(int signal) { g_signal = signal; }

}  // namespace

void install_interrupt_handlers() {
  g_signal = 0;
  std::signal(SIGINT, remember_signal);
  std::signal(SIGTERM, remember_signal);
}

int interrupt_signal() { return g_signal; }

}  // namespace hvisim
