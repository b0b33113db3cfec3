#pragma once
// VtuSnapshot: a VTK XML UnstructuredGrid (.vtu) file built in memory, independent of the
// solver. Binary appended raw encoding (UInt64 size headers, little endian): compact,
// exact, and read directly by ParaView and VisIt.
//
// Points always have 3 components (z = 0 in 2D). Polylines become VTK_POLY_LINE cells
// (one per fibre); every point in no polyline becomes a VTK_VERTEX cell so that it is
// visible. Call set_points() first; every array must then have one value per point.
#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/real.hpp"

namespace ecc {

class VtuSnapshot {
public:
    // z may be empty (2D): the z coordinate is then 0. Throws std::invalid_argument on
    // mismatched lengths, std::logic_error once arrays or polylines have been added.
    void set_points(std::span<const Real> x, std::span<const Real> y, std::span<const Real> z);

    // Point data arrays. Names must be unique and non-empty (std::invalid_argument).
    void add_scalar(std::string_view name, std::span<const Real> values);
    void add_scalar(std::string_view name, std::span<const std::int32_t> values);
    void add_scalar(std::string_view name, std::span<const std::uint8_t> values);
    // A 3-component array; z may be empty (2D), written as 0.
    void add_vector(std::string_view name, std::span<const Real> x, std::span<const Real> y,
                    std::span<const Real> z);

    // One VTK_POLY_LINE cell through the given points, in order (at least 2).
    void add_polyline(std::span<const std::uint32_t> point_indices);

    std::size_t point_count() const { return points_.size() / 3; }
    std::size_t cell_count() const;

    std::string to_string() const;
    // Atomic (write_file_atomically); throws OutputError naming the path.
    void write(const std::filesystem::path& path) const;

private:
    struct DataArray {
        std::string name;
        std::string_view type; // VTK type name, e.g. "Float64"
        int components;
        std::string bytes; // the values, raw little endian
    };

    void check_new_array(std::string_view name, std::size_t values) const;

    std::vector<Real> points_; // interleaved x, y, z
    std::vector<DataArray> point_data_;
    std::vector<std::int64_t> polyline_connectivity_;
    std::vector<std::int64_t> polyline_ends_; // offset one past each polyline's last point
};

} // namespace ecc
