#pragma once
// PvdIndex: the ParaView time index (.pvd) of a run's snapshots. Rewritten (atomically)
// after each snapshot, so that a run stopped at any point leaves a valid index.
#include <filesystem>
#include <string>
#include <vector>

namespace ecc {

class PvdIndex {
public:
    // `file` is relative to the directory of the .pvd file.
    void add(double time_s, const std::filesystem::path& file);
    std::size_t size() const { return entries_.size(); }

    struct Entry {
        double time_s;
        std::string file;
    };
    const std::vector<Entry>& entries() const { return entries_; }

    std::string to_string() const;
    // Atomic; throws OutputError naming the path.
    void write(const std::filesystem::path& path) const;

private:
    std::vector<Entry> entries_;
};

} // namespace ecc
