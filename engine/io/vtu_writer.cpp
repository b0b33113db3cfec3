#include "io/vtu_writer.hpp"

#include <algorithm>
#include <bit>
#include <stdexcept>

#include <fmt/format.h>

#include "io/atomic_file.hpp"

namespace ecc {

static_assert(std::endian::native == std::endian::little,
              "the .vtu writer copies values as they are in memory and declares LittleEndian");

namespace {

constexpr std::uint8_t vtk_vertex = 1;
constexpr std::uint8_t vtk_poly_line = 4;

template <class T>
void append_raw(std::string& out, std::span<const T> values) {
    out.append(reinterpret_cast<const char*>(values.data()), values.size_bytes());
}

template <class T>
void append_raw(std::string& out, const T& value) {
    append_raw(out, std::span<const T>(&value, 1));
}

// Interleaves up to three component arrays; an empty z is written as 0.
std::vector<Real> interleave(std::span<const Real> x, std::span<const Real> y,
                             std::span<const Real> z) {
    std::vector<Real> xyz(3 * x.size());
    for (std::size_t i = 0; i < x.size(); ++i) {
        xyz[3 * i] = x[i];
        xyz[3 * i + 1] = y[i];
        xyz[3 * i + 2] = z.empty() ? Real{0} : z[i];
    }
    return xyz;
}

void check_components(std::span<const Real> x, std::span<const Real> y, std::span<const Real> z,
                      std::string_view what) {
    if (y.size() != x.size() || (!z.empty() && z.size() != x.size())) {
        throw std::invalid_argument(
            fmt::format("VtuSnapshot: the components of '{}' differ in length", what));
    }
}

std::string xml_escaped(std::string_view text) {
    std::string out;
    for (const char c : text) {
        switch (c) {
        case '&':
            out += "&amp;";
            break;
        case '<':
            out += "&lt;";
            break;
        case '>':
            out += "&gt;";
            break;
        case '"':
            out += "&quot;";
            break;
        default:
            out += c;
        }
    }
    return out;
}

// Lays out the appended block: each array is a UInt64 byte count followed by its bytes,
// and its offset is counted from the first byte after the '_' marker.
class AppendedData {
public:
    std::uint64_t add(std::string_view bytes) {
        const std::uint64_t offset = data_.size();
        append_raw(data_, static_cast<std::uint64_t>(bytes.size()));
        data_ += bytes;
        return offset;
    }
    const std::string& bytes() const { return data_; }

private:
    std::string data_;
};

template <class T>
std::string raw_bytes(std::span<const T> values) {
    std::string out;
    append_raw(out, values);
    return out;
}

void append_data_array(std::string& xml, AppendedData& appended, std::string_view type,
                       std::string_view name, int components, std::string_view bytes) {
    xml += fmt::format("        <DataArray type=\"{}\" Name=\"{}\" NumberOfComponents=\"{}\" "
                       "format=\"appended\" offset=\"{}\"/>\n",
                       type, xml_escaped(name), components, appended.add(bytes));
}

struct Cells {
    std::vector<std::int64_t> connectivity;
    std::vector<std::int64_t> offsets;
    std::vector<std::uint8_t> types;
};

// The polylines first, then one vertex for every point that no polyline uses.
Cells make_cells(std::size_t points, std::span<const std::int64_t> polyline_connectivity,
                 std::span<const std::int64_t> polyline_ends) {
    Cells cells;
    cells.connectivity.assign(polyline_connectivity.begin(), polyline_connectivity.end());
    cells.offsets.assign(polyline_ends.begin(), polyline_ends.end());
    cells.types.assign(polyline_ends.size(), vtk_poly_line);
    std::vector<bool> in_polyline(points, false);
    for (const std::int64_t i : polyline_connectivity) {
        in_polyline[static_cast<std::size_t>(i)] = true;
    }
    for (std::size_t i = 0; i < points; ++i) {
        if (!in_polyline[i]) {
            cells.connectivity.push_back(static_cast<std::int64_t>(i));
            cells.offsets.push_back(static_cast<std::int64_t>(cells.connectivity.size()));
            cells.types.push_back(vtk_vertex);
        }
    }
    return cells;
}

} // namespace

void VtuSnapshot::set_points(std::span<const Real> x, std::span<const Real> y,
                             std::span<const Real> z) {
    if (!point_data_.empty() || !polyline_ends_.empty()) {
        throw std::logic_error("VtuSnapshot: set_points must come before arrays and polylines");
    }
    check_components(x, y, z, "points");
    points_ = interleave(x, y, z);
}

void VtuSnapshot::check_new_array(std::string_view name, std::size_t values) const {
    if (name.empty()) {
        throw std::invalid_argument("VtuSnapshot: an array needs a name");
    }
    if (std::any_of(point_data_.begin(), point_data_.end(),
                    [name](const DataArray& a) { return a.name == name; })) {
        throw std::invalid_argument(fmt::format("VtuSnapshot: duplicate array '{}'", name));
    }
    if (values != point_count()) {
        throw std::invalid_argument(fmt::format(
            "VtuSnapshot: array '{}' has {} values for {} points", name, values, point_count()));
    }
}

void VtuSnapshot::add_scalar(std::string_view name, std::span<const Real> values) {
    check_new_array(name, values.size());
    point_data_.push_back({std::string(name), "Float64", 1, raw_bytes(values)});
}

void VtuSnapshot::add_scalar(std::string_view name, std::span<const std::int32_t> values) {
    check_new_array(name, values.size());
    point_data_.push_back({std::string(name), "Int32", 1, raw_bytes(values)});
}

void VtuSnapshot::add_scalar(std::string_view name, std::span<const std::uint8_t> values) {
    check_new_array(name, values.size());
    point_data_.push_back({std::string(name), "UInt8", 1, raw_bytes(values)});
}

void VtuSnapshot::add_vector(std::string_view name, std::span<const Real> x,
                             std::span<const Real> y, std::span<const Real> z) {
    check_components(x, y, z, name);
    check_new_array(name, x.size());
    const std::vector<Real> xyz = interleave(x, y, z);
    point_data_.push_back({std::string(name), "Float64", 3, raw_bytes(std::span(xyz))});
}

void VtuSnapshot::add_polyline(std::span<const std::uint32_t> point_indices) {
    if (point_indices.size() < 2) {
        throw std::invalid_argument("VtuSnapshot: a polyline needs at least 2 points");
    }
    for (const std::uint32_t i : point_indices) {
        if (i >= point_count()) {
            throw std::invalid_argument(fmt::format(
                "VtuSnapshot: polyline point {} out of range ({} points)", i, point_count()));
        }
    }
    polyline_connectivity_.insert(polyline_connectivity_.end(), point_indices.begin(),
                                  point_indices.end());
    polyline_ends_.push_back(static_cast<std::int64_t>(polyline_connectivity_.size()));
}

std::size_t VtuSnapshot::cell_count() const {
    return make_cells(point_count(), polyline_connectivity_, polyline_ends_).types.size();
}

std::string VtuSnapshot::to_string() const {
    const Cells cells = make_cells(point_count(), polyline_connectivity_, polyline_ends_);
    AppendedData appended;
    std::string xml = "<?xml version=\"1.0\"?>\n"
                      "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" "
                      "byte_order=\"LittleEndian\" header_type=\"UInt64\">\n"
                      "  <UnstructuredGrid>\n";
    xml += fmt::format("    <Piece NumberOfPoints=\"{}\" NumberOfCells=\"{}\">\n", point_count(),
                       cells.types.size());
    xml += "      <PointData>\n";
    for (const DataArray& a : point_data_) {
        append_data_array(xml, appended, a.type, a.name, a.components, a.bytes);
    }
    xml += "      </PointData>\n"
           "      <Points>\n";
    append_data_array(xml, appended, "Float64", "Points", 3, raw_bytes(std::span(points_)));
    xml += "      </Points>\n"
           "      <Cells>\n";
    append_data_array(xml, appended, "Int64", "connectivity", 1,
                      raw_bytes(std::span(cells.connectivity)));
    append_data_array(xml, appended, "Int64", "offsets", 1, raw_bytes(std::span(cells.offsets)));
    append_data_array(xml, appended, "UInt8", "types", 1, raw_bytes(std::span(cells.types)));
    xml += "      </Cells>\n"
           "    </Piece>\n"
           "  </UnstructuredGrid>\n"
           "  <AppendedData encoding=\"raw\">\n"
           "   _";
    xml += appended.bytes();
    xml += "\n  </AppendedData>\n"
           "</VTKFile>\n";
    return xml;
}

void VtuSnapshot::write(const std::filesystem::path& path) const {
    write_file_atomically(path, to_string());
}

} // namespace ecc
