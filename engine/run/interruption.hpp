#pragma once
// SIGINT / SIGTERM during a run: the first signal asks the run to stop after the current
// step (the run loop then writes a checkpoint and a snapshot, marks the summary
// `interrupted` and the process exits with 130); a second signal restores the default
// handling and exits at once with 128 + the signal's number. Every output file is written
// atomically (io/atomic_file.hpp), so exiting at any point leaves no half-written file,
// only, at worst, a stale temporary beside it.
namespace ecc {

inline constexpr int exit_interrupted = 130;

// Installs the handlers while it lives (the run driver holds one over a run); restores the
// previous handling when it goes.
class InterruptionHandlers {
public:
    InterruptionHandlers();
    ~InterruptionHandlers();
    InterruptionHandlers(const InterruptionHandlers&) = delete;
    InterruptionHandlers& operator=(const InterruptionHandlers&) = delete;
};

// True once a stop was asked for (by a signal or request_interruption()).
bool interruption_requested();
// What the first signal does; tests call it to interrupt a run at a chosen step.
void request_interruption();
// Forgets a request (a new run in the same process).
void clear_interruption();

} // namespace ecc
