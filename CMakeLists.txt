cmake_minimum_required(VERSION 3.25)
project(ecc_engine VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "SPH engine for fresh fibre-reinforced ECC")

if(CMAKE_SOURCE_DIR STREQUAL CMAKE_BINARY_DIR)
    message(FATAL_ERROR "In-source builds are not supported: use `cmake --preset release`.")
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# -march=native: on by default for Release builds (the engine is built where it runs).
if(CMAKE_BUILD_TYPE STREQUAL "Release")
    set(_ecc_native_default ON)
else()
    set(_ecc_native_default OFF)
endif()
option(ECC_NATIVE "Compile with -march=native" ${_ecc_native_default})
option(ECC_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(ECC_SANITIZE_THREAD "Build with ThreadSanitizer (the TBB-threaded loops)" OFF)
option(ECC_BUILD_TESTS "Build the GoogleTest suites" ON)
option(ECC_BUILD_BENCH "Build the Google Benchmark programs" ON)

# Every dependency is a Debian package (see README "Dependencies").
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(xsimd 8 REQUIRED)
# Debian 12's xsimd target names "xtl" as a link dependency, but xsimd 8 is header-only
# and Debian ships no libxtl-dev: drop the dangling name.
set_property(TARGET xsimd PROPERTY INTERFACE_LINK_LIBRARIES "")
find_package(TBB REQUIRED)
find_package(tomlplusplus 3 REQUIRED)
find_package(CLI11 2 REQUIRED)
find_package(fmt 9 REQUIRED)
find_package(spdlog 1.10 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(ZLIB REQUIRED)
find_package(Python3 REQUIRED COMPONENTS Interpreter)
# Optional: `ecc_engine sweep` under mpirun (OpenMPI, Debian's libopenmpi-dev). Without it
# the sweep runs on one machine. The engine calls MPI's C API: no C++ bindings. The
# sanitizer presets leave it out (their test programs never start MPI).
option(ECC_MPI "Build the sweep's MPI ranks when MPI is found" ON)
if(ECC_MPI)
    set(MPI_CXX_SKIP_MPICXX ON)
    find_package(MPI COMPONENTS CXX)
endif()

add_library(ecc_options INTERFACE)
target_compile_options(ecc_options INTERFACE -Wall -Wextra -Wpedantic)
if(ECC_NATIVE)
    target_compile_options(ecc_options INTERFACE -march=native)
endif()
# -fno-sanitize-address-use-after-scope: poisoning every xsimd temporary as its scope opens
# and closes made the pair loops 10-15 times slower still (the short solver runs took
# minutes); heap, global and stack-buffer overflows are still caught.
if(ECC_SANITIZE)
    target_compile_options(ecc_options INTERFACE -fsanitize=address,undefined
                                                 -fno-sanitize-address-use-after-scope
                                                 -fno-omit-frame-pointer -fno-sanitize-recover=all)
    target_link_options(ecc_options INTERFACE -fsanitize=address,undefined)
endif()
# TSan sees the synchronisation inside oneTBB only if libtbb is instrumented too: the tsan
# preset points TBB_DIR at the one scripts/build-tsan-tbb.sh builds. find_package ignores a
# TBB_DIR without a TBBConfig.cmake and falls back to the system's, so refuse that one.
if(ECC_SANITIZE_THREAD AND TBB_DIR MATCHES "^/usr/")
    message(FATAL_ERROR "ECC_SANITIZE_THREAD needs a oneTBB built with -fsanitize=thread "
                        "(run scripts/build-tsan-tbb.sh), not the system's in ${TBB_DIR}")
endif()
if(ECC_SANITIZE_THREAD)
    target_compile_options(ecc_options INTERFACE -fsanitize=thread -fno-omit-frame-pointer)
    target_link_options(ecc_options INTERFACE -fsanitize=thread)
endif()

add_subdirectory(engine)
add_subdirectory(cases)

add_executable(ecc_engine engine/app/main.cpp)
target_link_libraries(ecc_engine PRIVATE ecc_cases ecc ecc_options)

if(ECC_BUILD_TESTS)
    find_package(GTest REQUIRED)
    enable_testing()
    add_subdirectory(tests)
endif()
if(ECC_BUILD_BENCH)
    find_package(benchmark REQUIRED)
    add_subdirectory(bench)
endif()
