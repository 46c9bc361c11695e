#pragma once
// SIGINT and SIGTERM in the command line (issue 19). The handler only records the signal (it may
// do nothing else safely); long work polls interruptRequested() and unwinds by throwing
// Interrupted, so every write path removes its temporary file on the way out. The executable then
// ends by the same signal (exitBySignal), as a shell or a farm manager expects. A second signal
// while the first is being handled ends the process at once (the default action).
#include <atomic>
#include <exception>
#include <string>

namespace glow {

class Interrupted : public std::exception {
 public:
  explicit Interrupted(int signal);
  int signal() const { return signal_; }
  const char* what() const noexcept override { return message_.c_str(); }

 private:
  int signal_;
  std::string message_;
};

// Installs the flag-only handler for SIGINT and SIGTERM (idempotent).
void installInterruptHandlers();

// The signal received since start-up, or 0. The flag itself, for code that polls an atomic.
int pendingInterrupt();
inline bool interruptRequested() { return pendingInterrupt() != 0; }
const std::atomic<int>& interruptFlag();
void throwIfInterrupted();

// Restores the default action of `signal` and raises it: the process ends as if the signal had
// not been caught (after the caller has cleaned up).
[[noreturn]] void exitBySignal(int signal);

}  // namespace glow
