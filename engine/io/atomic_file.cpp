#include "io/atomic_file.hpp"

#include <cerrno>
#include <cstring>
#include <string>

#include <fcntl.h>
#include <unistd.h>

#include <fmt/format.h>

#include "core/error.hpp"

namespace ecc {

namespace {

[[noreturn]] void fail(const std::filesystem::path& path, std::string_view what, int err) {
    throw OutputError(
        fmt::format("cannot write '{}': {} ({})", path.string(), what, std::strerror(err)));
}

} // namespace

void write_file_atomically(const std::filesystem::path& path, std::string_view contents) {
    const std::filesystem::path temporary =
        path.parent_path() / fmt::format(".{}.tmp{}", path.filename().string(), ::getpid());
    const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd < 0) {
        fail(path, "open", errno);
    }
    const char* data = contents.data();
    std::size_t left = contents.size();
    while (left > 0) {
        const ssize_t n = ::write(fd, data, left);
        if (n < 0) {
            if (errno == EINTR) {
                continue;
            }
            const int err = errno;
            ::close(fd);
            ::unlink(temporary.c_str());
            fail(path, "write", err);
        }
        data += n;
        left -= static_cast<std::size_t>(n);
    }
    if (::fsync(fd) != 0) {
        const int err = errno;
        ::close(fd);
        ::unlink(temporary.c_str());
        fail(path, "fsync", err);
    }
    if (::close(fd) != 0) {
        const int err = errno;
        ::unlink(temporary.c_str());
        fail(path, "close", err);
    }
    if (::rename(temporary.c_str(), path.c_str()) != 0) {
        const int err = errno;
        ::unlink(temporary.c_str());
        fail(path, "rename", err);
    }
}

void create_output_directory(const std::filesystem::path& dir) {
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec) {
        throw OutputError(
            fmt::format("cannot create output directory '{}': {}", dir.string(), ec.message()));
    }
}

} // namespace ecc
