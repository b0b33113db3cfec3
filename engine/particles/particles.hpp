#pragma once
// Particles: the one structure of arrays that owns every per-particle field.
//
// Each field is a contiguous, 64-byte aligned array (AlignedVector). Vector fields are
// stored one array per component, only for the case's dimension (2 or 3). The fibre
// link array is owned here too, so that reorder() moves every field and remaps every
// stored particle index in one call: no module can forget one.
//
// Adding a field: a member below plus one line in for_each_field(). Fields a module
// needs only for itself can be added at run time with add_real_field().
#include <cstdint>
#include <deque>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/aligned_vector.hpp"
#include "core/real.hpp"
#include "particles/fibre_links.hpp"
#include "particles/kind.hpp"

namespace ecc {

inline constexpr std::int32_t no_fibre = -1;

class Particles {
public:
    explicit Particles(int dimension);

    int dimension() const { return dimension_; }
    std::size_t size() const { return rho.size(); }

    // Appends one particle; velocity zero, pressure zero, no fibre. Returns its index.
    ParticleIndex add(Kind k, std::span<const Real> position, Real density, Real particle_mass,
                      std::int32_t fibre = no_fibre);
    void reserve(std::size_t n);

    // Moves every field (and remaps the fibre links) so that the particle that was at
    // index order[new] is afterwards at index new. `order` must be a permutation.
    void reorder(std::span<const ParticleIndex> order);

    // Removes the particles whose `removed` entry is non-zero, keeping the others in order
    // (and their links, remapped). For building a scene: every id becomes the particle's
    // new index, as if it had been added there. Throws std::invalid_argument when `removed`
    // has the wrong length or a link touches a removed particle.
    void erase(std::span<const std::uint8_t> removed);

    // A run-time field (sized like the others, zero-filled), reordered and resized with
    // the rest. Returns the existing one if the name is taken. References stay valid.
    AlignedVector<Real>& add_real_field(std::string_view name);
    AlignedVector<Real>* find_real_field(std::string_view name);

    // Calls f(array) for every per-particle array (every component of every field).
    template <class F>
    void for_each_field(F&& f) {
        for (int d = 0; d < dimension_; ++d) {
            f(x[d]);
            f(v[d]);
        }
        f(rho);
        f(p);
        f(mass);
        f(kind);
        f(fibre_id);
        f(id);
        for (auto& e : extra_) {
            f(e.values);
        }
    }

    // Position and velocity, one array per component (x[0] is the x coordinate).
    AlignedVector<Real> x[3];
    AlignedVector<Real> v[3];
    AlignedVector<Real> rho;  // density, kg/m^3
    AlignedVector<Real> p;    // pressure, Pa
    AlignedVector<Real> mass; // kg
    AlignedVector<Kind> kind;
    AlignedVector<std::int32_t> fibre_id; // no_fibre unless kind == Kind::fibre
    AlignedVector<ParticleIndex> id;      // the index the particle was added at: stable
    FibreLinks links;

private:
    struct NamedField {
        std::string name;
        AlignedVector<Real> values;
    };
    int dimension_;
    std::deque<NamedField> extra_;
};

} // namespace ecc
