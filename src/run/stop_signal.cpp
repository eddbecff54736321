#include "run/stop_signal.hpp"

#include <csignal>

namespace wavesph {
namespace {
volatile std::sig_atomic_t g_stop_signal = 0;
// The first SIGINT/SIGTERM asks the loop to stop; a second one stops the process at once.
extern "C" void on_stop_signal(int sig) {
  g_stop_signal = sig;
  std::signal(sig, SIG_DFL);
}
}  // namespace

void install_stop_handlers() {
  std::signal(SIGINT, on_stop_signal);
  std::signal(SIGTERM, on_stop_signal);
}

int stop_signal() { return g_stop_signal; }

}  // namespace wavesph
