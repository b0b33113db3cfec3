#pragma once
// The memory a run will need, estimated before its particles are allocated, against the
// machine's physical memory, so that a scene too fine for the machine is refused with
// its figures instead of growing until the allocator fails.
#include <cstddef>
#include <string>

#include <unistd.h>

#include <fmt/format.h>

namespace ecc {

// Physical memory of the machine, bytes (sysconf(_SC_PHYS_PAGES) pages).
inline double physical_memory_bytes() {
    const long pages = ::sysconf(_SC_PHYS_PAGES), page = ::sysconf(_SC_PAGE_SIZE);
    return pages > 0 && page > 0 ? static_cast<double>(pages) * static_cast<double>(page) : 0.0;
}

// Bytes a running flow case holds per SPH particle (fluid or boundary): its fields, the
// solver's per-particle arrays and its neighbour lists. Measured as the peak resident size
// over the particle count: 1.2 KiB for dambreak-2d at 68,000 particles, 1.7 KiB for
// dambreak-3d at 173,000; doubled for the fibres' links and the implicit solver's system.
inline double bytes_per_particle(int dimension) {
    return dimension == 2 ? 2048.0 : 4096.0;
}

// Bytes of the solver's two cell grids (fluid and walls) per cell of the domain: measured
// on slump with its cone lifted 5 to 20 m (the domain grows by 606,000 cells and 210 MiB a
// metre: 360 bytes a cell), rounded up; 2D taken the same, an upper bound (9 neighbour
// cells, not 27).
inline constexpr double bytes_per_cell = 512.0;

inline std::string format_bytes(double bytes) {
    return fmt::format("{:.3g} GiB", bytes / (1024.0 * 1024.0 * 1024.0));
}

} // namespace ecc
