#pragma once
// Errors that reach the user. Each carries one line of text; the command line prints it
// on stderr and exits with the status the error class names.
#include <stdexcept>
#include <string>

namespace ecc {

// Bad input: unknown case, unknown key, wrong type, value out of range, unreadable
// or malformed file. Exit status 2, nothing written.
class InputError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// A file or directory that cannot be created or written.
class OutputError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

inline constexpr int exit_bad_input = 2;
inline constexpr int exit_unstable = 3;
inline constexpr int exit_output = 4;
// Any other exception reaching the command line: a bug, reported as "internal error: ...".
inline constexpr int exit_internal = 5;

} // namespace ecc
