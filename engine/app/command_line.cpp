#include "app/command_line.hpp"

namespace ecc {
int run_command_line(int, char**) { return 0; }
} // namespace ecc
