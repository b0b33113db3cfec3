include(GoogleTest)

# One GoogleTest executable per folder: tests/<area>/*.cpp -> test_<area>.
# Tests in tests/validation/ are long runs: label "validation", outside the default set
# (the test presets exclude that label; run them with `ctest --preset validation`).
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
    if(area STREQUAL "validation")
        set(_label validation)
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
