#include "core/interrupt.h"

#include <signal.h>
#include <unistd.h>

#include <cstring>

namespace glow {

namespace {

std::atomic<int> gSignal{0};
static_assert(std::atomic<int>::is_always_lock_free, "the handler may only touch a lock-free atomic");

extern "C" void recordSignal(int signal) { gSignal.store(signal, std::memory_order_relaxed); }

}  // namespace

Interrupted::Interrupted(int signal)
    : signal_(signal), message_(std::string("interrupted by ") + (signal == SIGINT ? "SIGINT" : signal == SIGTERM ? "SIGTERM" : strsignal(signal))) {}

void installInterruptHandlers() {
  struct sigaction action {};
  action.sa_handler = recordSignal;
  sigemptyset(&action.sa_mask);
  // SA_RESTART: a read or write in progress carries on (the write path checks the flag itself);
  // SA_RESETHAND: a second signal takes the default action, for a user who insists.
  action.sa_flags = SA_RESTART | SA_RESETHAND;
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

int pendingInterrupt() { return gSignal.load(std::memory_order_relaxed); }

const std::atomic<int>& interruptFlag() { return gSignal; }

void throwIfInterrupted() {
  if (const int s = pendingInterrupt()) throw Interrupted(s);
}

void exitBySignal(int signal) {
  struct sigaction action {};
  action.sa_handler = SIG_DFL;
  sigemptyset(&action.sa_mask);
  sigaction(signal, &action, nullptr);
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, signal);
  sigprocmask(SIG_UNBLOCK, &set, nullptr);
  raise(signal);
  _exit(128 + signal);  // not reached for SIGINT/SIGTERM
}

}  // namespace glow
