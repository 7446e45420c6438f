#include "scx/experiments/interrupt.h"

#include <csignal>

namespace scx::experiments {
namespace {

volatile std::sig_atomic_t g_signal = 0;
struct sigaction g_old_int {
}, g_old_term{};

// Async-signal-safe: a flag, or for a repeated signal the default action.
void onSignal(int signal) {
  if (g_signal == signal) {
    struct sigaction fallback {};
    fallback.sa_handler = SIG_DFL;
    sigemptyset(&fallback.sa_mask);
    sigaction(signal, &fallback, nullptr);
    raise(signal);
    return;
  }
  if (g_signal == 0) g_signal = signal;
}

}  // namespace

// Without SA_RESTART, so that a blocking wait() returns EINTR and its loop looks at the flag.
InterruptGuard::InterruptGuard() {
  g_signal = 0;
  struct sigaction action {};
  action.sa_handler = onSignal;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, &g_old_int);
  sigaction(SIGTERM, &action, &g_old_term);
}

InterruptGuard::~InterruptGuard() {
  sigaction(SIGINT, &g_old_int, nullptr);
  sigaction(SIGTERM, &g_old_term, nullptr);
}

int interruptSignal() { return g_signal; }

}  // namespace scx::experiments
