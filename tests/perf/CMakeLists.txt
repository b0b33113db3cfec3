# Performance checks (label `perf`, in the default set): two script-based tests.
#
# perf_instructions: instructions per particle-step of a fixed small workload, counted by
# valgrind's callgrind and compared with perf/baseline/instructions.json (fails above +5 %).
# Valgrind 3.19 (Debian 12) cannot decode AVX-512, which -march=native emits on this
# machine, so the workload (bench/instructions_per_step.cpp) is linked against a second,
# portable copy of the solver's part of the engine compiled with -march=x86-64-v3 (AVX2 +
# FMA: 4-wide xsimd batches, the same code shape as the 8-wide AVX-512 one). Only the
# solver's part is compiled: the command line, the I/O, the analysis, the bridging model,
# the cases' geometry and measurements (scene/, measure/) and the run loop with its output
# and its checkpoints (run/flow_run.cpp, run_checkpoint.cpp) are left out (about a fifth of a full build's compile time).
# Counts depend on the compiler and the optimisation level, so the check exists only in a
# Release build without sanitizers.
if(CMAKE_BUILD_TYPE STREQUAL "Release" AND NOT ECC_SANITIZE)
    file(GLOB_RECURSE _portable_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/engine/*.cpp)
    list(FILTER _portable_sources EXCLUDE REGEX
         "/engine/(app|analysis|bridging|io|measure|scene)/|/engine/solver/(flow_run|run_checkpoint)\\.cpp$")
    # The checkpoint format: the solver's state I/O (flow_solver_checkpoint.cpp) needs it.
    list(APPEND _portable_sources ${PROJECT_SOURCE_DIR}/engine/io/checkpoint.cpp
         ${PROJECT_SOURCE_DIR}/engine/io/atomic_file.cpp)
    add_library(ecc_portable STATIC ${_portable_sources})
    target_include_directories(ecc_portable PUBLIC ${PROJECT_SOURCE_DIR}/engine)
    target_compile_definitions(ecc_portable PUBLIC ECC_VERSION="${PROJECT_VERSION}")
    target_compile_options(ecc_portable PUBLIC -Wall -Wextra -Wpedantic -march=x86-64-v3)
    target_link_libraries(ecc_portable
        PUBLIC Eigen3::Eigen xsimd TBB::tbb fmt::fmt spdlog::spdlog tomlplusplus::tomlplusplus
               nlohmann_json::nlohmann_json CLI11::CLI11 ZLIB::ZLIB)

    add_executable(instructions_per_step ${PROJECT_SOURCE_DIR}/bench/instructions_per_step.cpp)
    target_include_directories(instructions_per_step PRIVATE ${PROJECT_SOURCE_DIR})
    target_link_libraries(instructions_per_step PRIVATE ecc_portable)

    add_test(NAME perf_instructions
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_instructions.py
                     --program $<TARGET_FILE:instructions_per_step>
                     --baseline ${PROJECT_SOURCE_DIR}/perf/baseline/instructions.json
                     --build ${CMAKE_BINARY_DIR})
    set_tests_properties(perf_instructions PROPERTIES LABELS perf TIMEOUT 120)
endif()

# perf_dashboard: scripts/perf-dashboard.py draws its page from the fixed records in
# tests/perf/fixtures/; headless Chromium renders it (a screenshot that is not blank) and
# dumps its DOM, whose numbers must equal the records'.
add_test(NAME perf_dashboard COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test_dashboard.py)
set_tests_properties(perf_dashboard PROPERTIES LABELS perf TIMEOUT 180)
