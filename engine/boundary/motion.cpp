#include "boundary/motion.hpp"

#include <algorithm>
#include <stdexcept>
#include <vector>

namespace ecc {

MotionSchedule::MotionSchedule(const Vec3& velocity, Real start_time, Real end_time,
                               Real removal_time)
    : velocity_(velocity), start_time_(start_time), end_time_(end_time),
      removal_time_(removal_time) {
    if (!(end_time >= start_time)) {
        throw std::invalid_argument("MotionSchedule: the motion must end after it starts");
    }
}

MotionSchedule MotionSchedule::stationary() {
    return MotionSchedule({0, 0, 0}, 0, 0, never);
}

MotionSchedule MotionSchedule::translation(const Vec3& velocity, Real start_time, Real end_time) {
    return MotionSchedule(velocity, start_time, end_time, never);
}

MotionSchedule MotionSchedule::removal(Real time) {
    return MotionSchedule({0, 0, 0}, 0, 0, time);
}

MotionSchedule MotionSchedule::lift_then_removal(const Vec3& velocity, Real start_time,
                                                 Real clearance) {
    const Real speed = norm(velocity);
    if (!(speed > 0) || !(clearance > 0)) {
        throw std::invalid_argument(
            "MotionSchedule::lift_then_removal: speed and clearance must be positive");
    }
    const Real cleared_at = start_time + clearance / speed;
    return MotionSchedule(velocity, start_time, cleared_at, cleared_at);
}

Vec3 MotionSchedule::offset(Real t) const {
    const Real moving_for = std::clamp(t, start_time_, end_time_) - start_time_;
    return moving_for * velocity_;
}

Vec3 MotionSchedule::velocity(Real t) const {
    return t >= start_time_ && t < end_time_ ? velocity_ : Vec3{0, 0, 0};
}

void move_to_time(BoundaryParticles& walls, std::span<const BoundaryPart> parts, Real t) {
    struct PartState {
        Vec3 offset, velocity;
        Real acting;
    };
    std::vector<PartState> state;
    state.reserve(parts.size());
    for (const BoundaryPart& p : parts) {
        state.push_back({p.motion.offset(t), p.motion.velocity(t), p.motion.active(t) ? 1.0 : 0.0});
    }
    const int dimension = walls.dimension();
    for (std::size_t k = 0; k < walls.size(); ++k) {
        const PartState& s = state.at(walls.part[k]);
        for (int d = 0; d < dimension; ++d) {
            walls.x[d][k] = walls.x0[d][k] + s.offset[d];
            walls.v[d][k] = s.velocity[d];
        }
        walls.acting[k] = s.acting;
    }
}

} // namespace ecc
