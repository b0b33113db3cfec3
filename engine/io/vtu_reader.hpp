#pragma once
// Reader for the snapshots this engine writes (vtu_writer.hpp), not a general VTK reader: a
// VTK XML UnstructuredGrid with one Piece, binary appended raw encoding, UInt64 size headers,
// little endian; point arrays Float64, Int32 or UInt8; points Float64 x3; cells as Int64
// connectivity and offsets and UInt8 types. Also the run's time index (pvd_index.hpp).
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace ecc {

struct VtuPointArray {
    std::string name;
    int components = 1;
    // Interleaved components, as in the file.
    std::variant<std::vector<double>, std::vector<std::int32_t>, std::vector<std::uint8_t>> values;
};

struct VtuCells {
    std::vector<std::int64_t> connectivity;
    std::vector<std::int64_t> offsets; // one past each cell's last entry of connectivity
    std::vector<std::uint8_t> types;   // VTK cell types (1 vertex, 4 poly line)
};

struct VtuContents {
    std::vector<double> points; // interleaved x, y, z
    std::vector<VtuPointArray> point_data;
    VtuCells cells;

    std::size_t point_count() const { return points.size() / 3; }
    // nullptr if there is no array of that name.
    const VtuPointArray* find(std::string_view name) const;
};

inline constexpr std::uint8_t vtk_vertex_cell = 1;
inline constexpr std::uint8_t vtk_poly_line_cell = 4;

// Parses the bytes of a .vtu file; `source` names it in errors. Throws InputError
// ("<source>: <what is wrong>") for anything malformed or truncated.
VtuContents parse_vtu(std::string_view bytes, std::string_view source);

// Reads and parses the file; throws InputError naming it.
VtuContents read_vtu(const std::filesystem::path& file);

// The snapshot of the greatest timestep (the later entry on a tie) listed in a .pvd index,
// resolved against the index's directory. Throws InputError naming the index if it cannot be
// read or lists no data set.
std::filesystem::path last_pvd_snapshot(const std::filesystem::path& pvd_file);

} // namespace ecc
