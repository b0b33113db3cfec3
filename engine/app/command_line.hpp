#pragma once
// The ecc_engine command: parse the command line, run what it asks for, return the exit
// status (0 ok, 2 bad input, 3 unstable run, 4 output failure).
namespace ecc {
int run_command_line(int argc, char** argv);
} // namespace ecc
