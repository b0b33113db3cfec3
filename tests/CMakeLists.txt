include(GoogleTest)

# One GoogleTest executable per folder: tests/<area>/*.cpp -> test_<area>.
# Labels: tests/validation/ holds long runs, label "validation", outside the default set
# (run them with `ctest --preset validation`); tests/verification/ holds solver runs of a
# few seconds, label "verification": in the default set, left out by the sanitizer preset
# (they take minutes under ASan and add no coverage the short solver tests lack); the rest
# is "unit".
function(ecc_test_folder area)
    file(GLOB _sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/*.cpp)
    if(NOT _sources)
        return()
    endif()
    set(_target test_${area})
    add_executable(${_target} ${_sources})
    target_link_libraries(${_target} PRIVATE ecc_cases ecc ecc_options GTest::gtest GTest::gtest_main)
    target_include_directories(${_target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    target_compile_definitions(${_target} PRIVATE
        ECC_ENGINE_EXE="$<TARGET_FILE:ecc_engine>"
        ECC_PYTHON_EXE="${Python3_EXECUTABLE}"
        ECC_TESTS_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
    add_dependencies(${_target} ecc_engine)
    if(area STREQUAL "validation" OR area STREQUAL "verification")
        set(_label ${area})
    else()
        set(_label unit)
    endif()
    gtest_discover_tests(${_target} PROPERTIES LABELS ${_label} DISCOVERY_TIMEOUT 60)
endfunction()

file(GLOB _areas LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(area IN LISTS _areas)
    if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${area})
        ecc_test_folder(${area})
    endif()
endforeach()
# Script-based performance checks (the instruction count, the dashboard in a browser).
add_subdirectory(perf)
