#pragma once
// Wall time per phase of a run (neighbour search, the two passes, link forces, the
// implicit viscous solve, the implicit pressure solve, integration, output), accumulated by RAII
// scopes. A scope costs two steady_clock reads (tens of nanoseconds), negligible beside any phase
// it times.
#include <array>
#include <chrono>
#include <string_view>

namespace ecc {

enum class Phase {
    neighbours,
    gradient_pass,
    force_pass,
    link_forces,
    viscous_solve,
    pressure_solve,
    integration,
    output
};
inline constexpr std::size_t phase_count = 8;

constexpr std::string_view to_string(Phase p) {
    constexpr std::array<std::string_view, phase_count> names = {
        "neighbour_search", "gradient_pass",  "force_pass",  "link_forces",
        "viscous_solve",    "pressure_solve", "integration", "output"};
    return names[static_cast<std::size_t>(p)];
}

class PhaseTimes {
public:
    void add(Phase p, double seconds) { seconds_[static_cast<std::size_t>(p)] += seconds; }
    double seconds(Phase p) const { return seconds_[static_cast<std::size_t>(p)]; }
    double total() const {
        double sum = 0;
        for (const double s : seconds_) {
            sum += s;
        }
        return sum;
    }

private:
    std::array<double, phase_count> seconds_{};
};

// Adds the time from its construction to its destruction to one phase.
class ScopedPhase {
public:
    ScopedPhase(PhaseTimes& times, Phase phase)
        : times_(times), phase_(phase), start_(std::chrono::steady_clock::now()) {}
    ~ScopedPhase() {
        times_.add(
            phase_,
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count());
    }
    ScopedPhase(const ScopedPhase&) = delete;
    ScopedPhase& operator=(const ScopedPhase&) = delete;

private:
    PhaseTimes& times_;
    Phase phase_;
    std::chrono::steady_clock::time_point start_;
};

} // namespace ecc
