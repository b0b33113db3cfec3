#include "io/pvd_index.hpp"

#include <stdexcept>

#include <fmt/format.h>

#include "io/atomic_file.hpp"

namespace ecc {

void PvdIndex::add(double time_s, const std::filesystem::path& file) {
    if (file.empty() || file.is_absolute()) {
        throw std::invalid_argument(
            fmt::format("PvdIndex: '{}' is not a relative file name", file.string()));
    }
    const std::string name = file.generic_string();
    if (name.find_first_of("&<>\"") != std::string::npos) {
        throw std::invalid_argument(
            fmt::format("PvdIndex: '{}' has a character XML would need escaped", name));
    }
    entries_.push_back({time_s, name});
}

std::string PvdIndex::to_string() const {
    std::string xml = "<?xml version=\"1.0\"?>\n"
                      "<VTKFile type=\"Collection\" version=\"1.0\" byte_order=\"LittleEndian\">\n"
                      "  <Collection>\n";
    for (const Entry& e : entries_) {
        // {} prints the shortest text that reads back as the same double.
        xml += fmt::format("    <DataSet timestep=\"{}\" group=\"\" part=\"0\" file=\"{}\"/>\n",
                           e.time_s, e.file);
    }
    xml += "  </Collection>\n"
           "</VTKFile>\n";
    return xml;
}

void PvdIndex::write(const std::filesystem::path& path) const {
    write_file_atomically(path, to_string());
}

} // namespace ecc
