#include "io/checkpoint.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>

#include <fcntl.h>
#include <unistd.h>
#include <zlib.h>

#include <fmt/format.h>

#include "core/error.hpp"
#include "io/atomic_file.hpp"

namespace ecc {

namespace {

constexpr char magic[8] = {'E', 'C', 'C', 'C', 'K', 'P', 'T', '\n'};

std::uint32_t crc32_of(std::string_view bytes) {
    uLong crc = ::crc32(0L, Z_NULL, 0);
    // zlib takes at most a uInt per call.
    constexpr std::size_t chunk = std::size_t{1} << 30;
    for (std::size_t at = 0; at < bytes.size(); at += chunk) {
        const std::size_t n = std::min(chunk, bytes.size() - at);
        crc = ::crc32(crc, reinterpret_cast<const Bytef*>(bytes.data() + at), static_cast<uInt>(n));
    }
    return static_cast<std::uint32_t>(crc);
}

template <class T>
void append(std::string& out, const T& v) {
    out.append(reinterpret_cast<const char*>(&v), sizeof v);
}

// Makes the rename durable: syncs the directory that holds the file (best effort: a
// file system that cannot sync directories still has the complete file).
void sync_directory(const std::filesystem::path& dir) {
    const int fd = ::open(dir.empty() ? "." : dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd >= 0) {
        ::fsync(fd);
        ::close(fd);
    }
}

[[noreturn]] void refuse(const std::filesystem::path& file, std::string_view why) {
    throw InputError(fmt::format("checkpoint '{}': {}", file.string(), why));
}

} // namespace

std::uint32_t case_hash(std::string_view config_toml) {
    return crc32_of(config_toml);
}

void CheckpointWriter::section(std::string_view name) {
    text(name);
}

void CheckpointWriter::text(std::string_view s) {
    value(static_cast<std::uint32_t>(s.size()));
    bytes(s.data(), s.size());
}

void CheckpointWriter::bytes(const void* data, std::size_t n) {
    payload_.append(static_cast<const char*>(data), n);
}

CheckpointReader::CheckpointReader(std::filesystem::path file, std::string payload)
    : file_(std::move(file)), payload_(std::move(payload)) {}

void CheckpointReader::mismatch(std::string_view what) const {
    refuse(file_, what);
}

void CheckpointReader::bytes(void* out, std::size_t n) {
    if (n > payload_.size() - position_) {
        mismatch("its payload ends early (it does not match this case)");
    }
    if (n == 0) {
        return; // an empty array: `out` may be null, which memcpy must not get
    }
    std::memcpy(out, payload_.data() + position_, n);
    position_ += n;
}

std::string CheckpointReader::text() {
    const auto n = value<std::uint32_t>();
    if (n > payload_.size() - position_) {
        mismatch("its payload ends early (it does not match this case)");
    }
    std::string s = payload_.substr(position_, n);
    position_ += n;
    return s;
}

void CheckpointReader::section(std::string_view name) {
    const std::string found = text();
    if (found != name) {
        mismatch(fmt::format("section '{}' where '{}' was expected (it does not match this case)",
                             found, name));
    }
}

std::size_t CheckpointReader::array_header(std::size_t element_size) {
    const auto size = value<std::uint32_t>();
    const auto count = value<std::uint64_t>();
    if (size != element_size) {
        mismatch(fmt::format("an array of {}-byte values where {}-byte ones were expected", size,
                             element_size));
    }
    if (count > (payload_.size() - position_) / element_size) {
        mismatch("its payload ends early (it does not match this case)");
    }
    return static_cast<std::size_t>(count);
}

void CheckpointReader::check_count(std::size_t found, std::size_t expected) const {
    if (found != expected) {
        mismatch(fmt::format("an array of {} values where this case has {} (it does not match "
                             "this case)",
                             found, expected));
    }
}

void CheckpointReader::finish() const {
    if (position_ != payload_.size()) {
        mismatch(fmt::format("{} bytes left over after the state (it does not match this case)",
                             payload_.size() - position_));
    }
}

void write_checkpoint(const std::filesystem::path& file, std::uint32_t hash,
                      const CheckpointWriter& payload) {
    const std::string_view version = ECC_VERSION;
    std::string out;
    out.reserve(payload.payload().size() + 64);
    out.append(magic, sizeof magic);
    append(out, checkpoint_format_version);
    append(out, static_cast<std::uint32_t>(version.size()));
    out.append(version);
    append(out, hash);
    append(out, static_cast<std::uint64_t>(payload.payload().size()));
    out.append(payload.payload());
    append(out, crc32_of(out));
    write_file_atomically(file, out);
    sync_directory(file.parent_path());
}

CheckpointReader read_checkpoint(const std::filesystem::path& file, std::uint32_t expected_hash) {
    std::ifstream in(file, std::ios::binary);
    if (!in) {
        refuse(file, fmt::format("cannot be read ({})", std::strerror(errno)));
    }
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (in.bad()) {
        refuse(file, "cannot be read (I/O error)");
    }
    std::size_t at = 0;
    auto take = [&](void* out, std::size_t n, std::string_view what) {
        if (n > bytes.size() - at) {
            refuse(file, fmt::format("truncated: {} bytes end inside the {}", bytes.size(), what));
        }
        std::memcpy(out, bytes.data() + at, n);
        at += n;
    };
    char found_magic[sizeof magic];
    if (bytes.size() < sizeof magic) {
        refuse(file, fmt::format("not an ecc_engine checkpoint ({} bytes)", bytes.size()));
    }
    take(found_magic, sizeof magic, "header");
    if (std::memcmp(found_magic, magic, sizeof magic) != 0) {
        refuse(file, "not an ecc_engine checkpoint (wrong magic bytes)");
    }
    std::uint32_t format = 0;
    take(&format, sizeof format, "header");
    if (format != checkpoint_format_version) {
        refuse(file, fmt::format("checkpoint format {}; this ecc_engine {} reads format {}", format,
                                 ECC_VERSION, checkpoint_format_version));
    }
    std::uint32_t version_size = 0;
    take(&version_size, sizeof version_size, "header");
    if (version_size > 256) {
        refuse(file, "corrupted: implausible engine version length");
    }
    std::string version(version_size, '\0');
    take(version.data(), version_size, "header");
    std::uint32_t hash = 0;
    std::uint64_t payload_size = 0;
    take(&hash, sizeof hash, "header");
    take(&payload_size, sizeof payload_size, "header");
    const std::size_t expected_size = at + payload_size + sizeof(std::uint32_t);
    if (payload_size > bytes.size() || bytes.size() != expected_size) {
        refuse(file,
               fmt::format("truncated or padded: {} bytes, the header announces {}", bytes.size(),
                           payload_size > bytes.size() ? std::string("more")
                                                       : std::to_string(expected_size)));
    }
    std::uint32_t checksum = 0;
    std::memcpy(&checksum, bytes.data() + bytes.size() - sizeof checksum, sizeof checksum);
    if (crc32_of(std::string_view(bytes).substr(0, bytes.size() - sizeof checksum)) != checksum) {
        refuse(file, "corrupted: checksum mismatch");
    }
    if (version != ECC_VERSION) {
        refuse(file, fmt::format("written by ecc_engine {}; this is {} (restart with that "
                                 "version, or rerun the case)",
                                 version, ECC_VERSION));
    }
    if (hash != expected_hash) {
        refuse(file, fmt::format("written for another configuration (case hash {:08x}, this "
                                 "run's config.toml hashes to {:08x})",
                                 hash, expected_hash));
    }
    return CheckpointReader(file, bytes.substr(at, payload_size));
}

} // namespace ecc
