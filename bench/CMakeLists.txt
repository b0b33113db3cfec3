# One Google Benchmark program per bench/bench_*.cpp. Run them with
# `scripts/run-benchmarks.sh`, which writes JSON under perf/bench/.
file(GLOB _benches CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
foreach(src IN LISTS _benches)
    get_filename_component(name ${src} NAME_WE)
    add_executable(${name} ${src})
    target_link_libraries(${name} PRIVATE ecc_cases ecc ecc_options benchmark::benchmark)
endforeach()
