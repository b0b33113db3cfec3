#pragma once
// Prescribed motions of boundary parts (model.md section 4, "Moving boundaries"): the slump
// cone lifted at 0.1 m/s from t = 0, a funnel lid or a U-box gate removed at a given time,
// instantly or after being lifted clear at a given speed.
//
// A schedule is a translation at a constant velocity over [start, end) (zero velocity for a
// stationary part) followed, optionally, by removal at removal_time: from then on the
// part's particles stop acting (acting = 0). The part is at its initial position x0 until
// start, moves with the velocity during [start, end), and stays where it stopped after end.
// Vectors are in the case's axes: 2D (x, z) in components 0 and 1.
#include <limits>
#include <span>
#include <string>

#include "boundary/boundary_particles.hpp"
#include "boundary/vec3.hpp"
#include "core/real.hpp"

namespace ecc {

inline constexpr Real never = std::numeric_limits<Real>::infinity();

class MotionSchedule {
public:
    static MotionSchedule stationary();
    // Moves at `velocity` from start_time until end_time (never: for ever).
    static MotionSchedule translation(const Vec3& velocity, Real start_time, Real end_time = never);
    // Stays in place and stops acting at `time` (instant removal).
    static MotionSchedule removal(Real time);
    // Moves at `velocity` from start_time over `clearance` metres, then stops acting.
    static MotionSchedule lift_then_removal(const Vec3& velocity, Real start_time, Real clearance);

    Vec3 offset(Real t) const;   // position at t minus the initial position
    Vec3 velocity(Real t) const; // the velocity during [start, end), else zero
    bool active(Real t) const { return t < removal_time_; }

    Real start_time() const { return start_time_; }
    Real end_time() const { return end_time_; }
    Real removal_time() const { return removal_time_; }

private:
    MotionSchedule(const Vec3& velocity, Real start_time, Real end_time, Real removal_time);

    Vec3 velocity_{};
    Real start_time_ = 0;
    Real end_time_ = 0;
    Real removal_time_ = never;
};

struct BoundaryPart {
    std::string name;
    MotionSchedule motion = MotionSchedule::stationary();
    // A solid body its dummies fill through (the U-box's bars): they take fluid neighbours
    // on every side. Otherwise a dummy takes only the fluid in front of its own face
    // (walls.md section 1), which keeps a thin sheet wetted on both faces from passing
    // pressure, but leaves a particle in front of a bar 3 dx across with two dummies a row.
    bool seen_from_every_side = false;
};

// Moves every boundary particle to time t: x = x0 + offset of its part, v = its part's
// velocity, acting = 1 while its part is active, else 0. parts[id] is the part PartId id
// names (std::out_of_range for a particle of an unknown part).
void move_to_time(BoundaryParticles& walls, std::span<const BoundaryPart> parts, Real t);

} // namespace ecc
