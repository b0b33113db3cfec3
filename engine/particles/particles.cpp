#include "particles/particles.hpp"

#include <algorithm>
#include <cassert>
#include <stdexcept>

#include <tbb/parallel_for.h>

namespace ecc {

Particles::Particles(int dimension) : dimension_(dimension) {
    if (dimension != 2 && dimension != 3) {
        throw std::invalid_argument("Particles: dimension must be 2 or 3");
    }
}

void Particles::reserve(std::size_t n) {
    for_each_field([n](auto& a) { a.reserve(n); });
}

ParticleIndex Particles::add(Kind k, std::span<const Real> position, Real density,
                             Real particle_mass, std::int32_t fibre) {
    assert(position.size() == static_cast<std::size_t>(dimension_));
    const auto index = static_cast<ParticleIndex>(size());
    for (int d = 0; d < dimension_; ++d) {
        x[d].push_back(position[d]);
        v[d].push_back(0);
    }
    rho.push_back(density);
    p.push_back(0);
    mass.push_back(particle_mass);
    kind.push_back(k);
    fibre_id.push_back(fibre);
    id.push_back(index);
    for (auto& e : extra_) {
        e.values.push_back(0);
    }
    return index;
}

namespace {

// The array each field is gathered into, one per element type and calling thread, kept
// between calls: a fresh array per field costs a zero fill and page faults on every
// re-sort (they were ~60 % of a 1e6-particle neighbour build). After the gather the field
// and the scratch swap buffers, so the scratch keeps one buffer of the field size.
template <class T>
AlignedVector<T>& permute_scratch() {
    thread_local AlignedVector<T> scratch;
    return scratch;
}

template <class T>
void permute(AlignedVector<T>& field, std::span<const ParticleIndex> order) {
    AlignedVector<T>& moved = permute_scratch<T>();
    moved.resize(field.size());
    const T* from = field.data();
    T* to = moved.data();
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, order.size(), 4096),
                      [=](const tbb::blocked_range<std::size_t>& r) {
                          for (std::size_t i = r.begin(); i != r.end(); ++i) {
                              to[i] = from[order[i]];
                          }
                      });
    field.swap(moved);
}

} // namespace

void Particles::reorder(std::span<const ParticleIndex> order) {
    const std::size_t n = size();
    if (order.size() != n) {
        throw std::invalid_argument("Particles::reorder: permutation has the wrong length");
    }
    for_each_field([order](auto& a) { permute(a, order); });

    if (links.empty()) {
        return;
    }
    std::vector<ParticleIndex> new_index(n);
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 4096),
                      [&](const tbb::blocked_range<std::size_t>& r) {
                          for (std::size_t i = r.begin(); i != r.end(); ++i) {
                              new_index[order[i]] = static_cast<ParticleIndex>(i);
                          }
                      });
    links.remap(new_index);
}

void Particles::erase(std::span<const std::uint8_t> removed) {
    const std::size_t n = size();
    if (removed.size() != n) {
        throw std::invalid_argument("Particles::erase: the removal mask has the wrong length");
    }
    constexpr auto gone = static_cast<ParticleIndex>(-1);
    std::vector<ParticleIndex> new_index(n, gone);
    ParticleIndex kept = 0;
    for (std::size_t a = 0; a < n; ++a) {
        if (!removed[a]) {
            new_index[a] = kept++;
        }
    }
    for (const FibreLink& l : links.all()) {
        if (new_index[l.i] == gone || new_index[l.j] == gone) {
            throw std::invalid_argument(
                "Particles::erase: a fibre link touches a removed particle");
        }
    }
    for_each_field([&](auto& field) {
        std::size_t to = 0;
        for (std::size_t a = 0; a < n; ++a) {
            if (!removed[a]) {
                field[to++] = field[a];
            }
        }
        field.resize(to);
    });
    for (std::size_t a = 0; a < id.size(); ++a) {
        id[a] = static_cast<ParticleIndex>(a);
    }
    links.remap(new_index);
}

AlignedVector<Real>& Particles::add_real_field(std::string_view name) {
    if (auto* existing = find_real_field(name)) {
        return *existing;
    }
    extra_.push_back({std::string(name), AlignedVector<Real>(size(), Real{0})});
    return extra_.back().values;
}

AlignedVector<Real>* Particles::find_real_field(std::string_view name) {
    auto it = std::find_if(extra_.begin(), extra_.end(),
                           [name](const NamedField& e) { return e.name == name; });
    return it == extra_.end() ? nullptr : &it->values;
}

} // namespace ecc
