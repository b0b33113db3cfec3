# libecc: everything that computes. Sources are found by folder (engine/<area>/*.cpp);
# a new file in an existing folder needs no edit here.
file(GLOB_RECURSE ECC_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER ECC_SOURCES EXCLUDE REGEX "/app/main\\.cpp$")

add_library(ecc STATIC ${ECC_SOURCES})
target_include_directories(ecc PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
set(ECC_PLOT_PYTHON "/usr/bin/python3" CACHE FILEPATH
    "Python interpreter with matplotlib (Debian's python3-matplotlib) for the PNG plots")
target_compile_definitions(ecc
    PUBLIC ECC_VERSION="${PROJECT_VERSION}"
    PRIVATE ECC_PLOT_PYTHON="${ECC_PLOT_PYTHON}" ECC_SCRIPTS_DIR="${PROJECT_SOURCE_DIR}/scripts")
target_link_libraries(ecc
    PUBLIC Eigen3::Eigen xsimd TBB::tbb fmt::fmt spdlog::spdlog tomlplusplus::tomlplusplus
           nlohmann_json::nlohmann_json
           CLI11::CLI11 ZLIB::ZLIB
    PRIVATE ecc_options)
if(MPI_CXX_FOUND)
    target_link_libraries(ecc PUBLIC MPI::MPI_CXX)
    target_compile_definitions(ecc PRIVATE ECC_WITH_MPI)
endif()
