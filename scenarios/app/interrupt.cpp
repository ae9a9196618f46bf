#include "interrupt.hpp"

#include <signal.h>

namespace aerobull::app {
namespace {

// lock-free atomics are the only shared state a signal handler may touch
std::atomic<bool> g_interrupt_seen{false};
std::atomic<int> g_interrupt_signal{0};
std::atomic<InterruptHandlers::Hook> g_interrupt_hook{nullptr};
struct sigaction g_previous_sigint {};
struct sigaction g_previous_sigterm {};

extern "C" void recordInterruptSignal(int signal) {
  int none = 0;
  g_interrupt_signal.compare_exchange_strong(none, signal);
  g_interrupt_seen.store(true);
  if (const InterruptHandlers::Hook hook = g_interrupt_hook.load()) hook();
}

}  // namespace

InterruptHandlers::InterruptHandlers(Hook hook) {
  g_interrupt_hook.store(hook);
  struct sigaction action {};
  action.sa_handler = recordInterruptSignal;
  sigemptyset(&action.sa_mask);
  // SA_RESTART: reads, writes and waitpid carry on; the loops see the flag at their next check
  action.sa_flags = SA_RESTART | SA_RESETHAND;
  ::sigaction(SIGINT, &action, &g_previous_sigint);
  ::sigaction(SIGTERM, &action, &g_previous_sigterm);
}

InterruptHandlers::~InterruptHandlers() {
  ::sigaction(SIGINT, &g_previous_sigint, nullptr);
  ::sigaction(SIGTERM, &g_previous_sigterm, nullptr);
  g_interrupt_hook.store(nullptr);
}

const std::atomic<bool>& interruptFlag() { return g_interrupt_seen; }

bool interrupted() { return g_interrupt_seen.load(); }

const char* interruptName() { return g_interrupt_signal.load() == SIGTERM ? "SIGTERM" : "SIGINT"; }

int interruptExitCode() { return 128 + (g_interrupt_signal.load() == SIGTERM ? SIGTERM : SIGINT); }

}  // namespace aerobull::app
