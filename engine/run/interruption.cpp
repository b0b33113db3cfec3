#include "run/interruption.hpp"

#include <atomic>
#include <csignal>

#include <unistd.h>

#include "io/plots.hpp"

namespace ecc {

namespace {

std::atomic<bool> requested{false};
static_assert(std::atomic<bool>::is_always_lock_free, "the signal handler needs a lock-free flag");

struct sigaction previous_int {};
struct sigaction previous_term {};

extern "C" void on_signal(int signal) {
    if (requested.exchange(true)) { // the second one: stop now, with the plotting child
        stop_plotting();
        std::signal(signal, SIG_DFL);
        ::_exit(128 + signal);
    }
}

} // namespace

InterruptionHandlers::InterruptionHandlers() {
    struct sigaction action {};
    action.sa_handler = on_signal;
    sigemptyset(&action.sa_mask);
    action.sa_flags = SA_RESTART; // a write in progress is resumed, not failed with EINTR
    sigaction(SIGINT, &action, &previous_int);
    sigaction(SIGTERM, &action, &previous_term);
}

InterruptionHandlers::~InterruptionHandlers() {
    sigaction(SIGINT, &previous_int, nullptr);
    sigaction(SIGTERM, &previous_term, nullptr);
}

bool interruption_requested() {
    return requested.load(std::memory_order_relaxed);
}

void request_interruption() {
    requested.store(true, std::memory_order_relaxed);
}

void clear_interruption() {
    requested.store(false, std::memory_order_relaxed);
}

} // namespace ecc
