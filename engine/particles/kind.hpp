#pragma once
#include <cstdint>
#include <string_view>

namespace ecc {

// What a particle is. Mortar and fibre particles are SPH particles (they enter every
// sum); boundary particles act only through the wall force (model.md section 4).
enum class Kind : std::uint8_t { mortar = 0, fibre = 1, boundary = 2 };

constexpr std::string_view to_string(Kind k) {
    switch (k) {
    case Kind::mortar:
        return "mortar";
    case Kind::fibre:
        return "fibre";
    case Kind::boundary:
        return "boundary";
    }
    return "unknown";
}

} // namespace ecc
