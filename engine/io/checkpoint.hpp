#pragma once
// Checkpoint files: the complete state of a run in one binary file, so that a restart
// continues it bit for bit (docs/user-guide.md, "Outputs": checkpoint.bin).
//
// Layout (native byte order; the magic's bytes tell a foreign order apart):
//   magic "ECCCKPT\n" (8 bytes) | u32 format version | u32 n + n bytes: engine version |
//   u32 case hash (CRC-32 of the resolved configuration's TOML text) | u64 payload size |
//   payload | u32 CRC-32 of every byte before it.
// The payload is a sequence of named sections; what goes into them is the writer's
// business (FlowSolver::save_state, the run loop). The file is written atomically
// (temporary name, fsync, rename, then the directory is synced), so the previous
// checkpoint stays in place until the new one is complete.
//
// Reading checks, in this order, and refuses with an InputError of one line naming the
// file: readable, the magic, the format version, complete (not truncated), the checksum,
// the engine version, the case hash; then while the payload is read, every section name,
// array size and the end of the payload.
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>

#include "core/aligned_vector.hpp"

namespace ecc {

inline constexpr std::uint32_t checkpoint_format_version =
    3; // 2: boundary depth; 3: pressure solves
inline constexpr std::string_view checkpoint_file_name = "checkpoint.bin";

// CRC-32 (zlib) of a text: the case hash of a resolved configuration.
std::uint32_t case_hash(std::string_view config_toml);

// Builds a checkpoint's payload in memory.
class CheckpointWriter {
public:
    // Starts a named section (its name is checked when it is read back).
    void section(std::string_view name);
    template <class T>
    void value(const T& v) {
        static_assert(std::is_trivially_copyable_v<T>);
        bytes(&v, sizeof v);
    }
    void text(std::string_view s);
    // An array with its element size and count.
    template <class T>
    void array(std::span<const T> values) {
        static_assert(std::is_trivially_copyable_v<T>);
        value(static_cast<std::uint32_t>(sizeof(T)));
        value(static_cast<std::uint64_t>(values.size()));
        bytes(values.data(), values.size_bytes());
    }
    template <class T>
    void array(const AlignedVector<T>& values) {
        array(std::span<const T>(values.data(), values.size()));
    }

    const std::string& payload() const { return payload_; }

private:
    void bytes(const void* data, std::size_t n);
    std::string payload_;
};

// Reads a payload back; every mismatch throws InputError naming the file.
class CheckpointReader {
public:
    CheckpointReader(std::filesystem::path file, std::string payload);

    void section(std::string_view name);
    template <class T>
    T value() {
        static_assert(std::is_trivially_copyable_v<T>);
        T v;
        bytes(&v, sizeof v);
        return v;
    }
    std::string text();
    // Reads an array written by CheckpointWriter::array into `values` (resized to it).
    template <class T>
    void array(AlignedVector<T>& values) {
        const std::size_t count = array_header(sizeof(T));
        values.resize(count);
        bytes(values.data(), count * sizeof(T));
    }
    // As array(), but the count must be `expected` (what this run's particles have).
    template <class T>
    void array_of_size(AlignedVector<T>& values, std::size_t expected) {
        check_count(array_header(sizeof(T)), expected);
        values.resize(expected);
        bytes(values.data(), expected * sizeof(T));
    }
    // Throws unless the whole payload was read.
    void finish() const;
    // Throws InputError "<file>: <what>".
    [[noreturn]] void mismatch(std::string_view what) const;
    const std::filesystem::path& file() const { return file_; }

private:
    void bytes(void* out, std::size_t n);
    std::size_t array_header(std::size_t element_size);
    void check_count(std::size_t found, std::size_t expected) const;

    std::filesystem::path file_;
    std::string payload_;
    std::size_t position_ = 0;
};

// Writes the checkpoint atomically; throws OutputError naming the path.
void write_checkpoint(const std::filesystem::path& file, std::uint32_t hash,
                      const CheckpointWriter& payload);

// Reads and checks a checkpoint (the order in the header comment); `expected_hash` is
// the case hash of the run that continues it. Throws InputError naming the file.
CheckpointReader read_checkpoint(const std::filesystem::path& file, std::uint32_t expected_hash);

} // namespace ecc
