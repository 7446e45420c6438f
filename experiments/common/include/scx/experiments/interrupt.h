#pragma once
// SIGINT and SIGTERM as a request to stop. While an InterruptGuard lives, the first of these signals
// only sets a flag that long loops poll (a mission ends its flight and writes what it has, a sweep
// stops its runs); the same signal a second time ends the process as usual (Ctrl-C twice). The old
// handlers come back with the guard's end.
namespace scx::experiments {

class InterruptGuard {
 public:
  InterruptGuard();
  ~InterruptGuard();
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;
};

// The signal that asked to stop (SIGINT, SIGTERM) since the latest guard began; 0 while none did.
int interruptSignal();

}  // namespace scx::experiments
