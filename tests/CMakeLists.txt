include(GoogleTest)

# One GoogleTest executable per folder: tests/<area>/*.cpp -> test_<area>.
# Labels: every test carries its folder's name (`solver`, `neighbours`, ...: the CI
# sanitizer job picks its subsets by it) and its kind: tests/validation/ holds long runs,
# label "validation", outside the default set (run them with `ctest --preset validation`);
# tests/verification/ holds solver runs of a few seconds, label "verification": in the
# default set, left out by the sanitizer presets (they take minutes under ASan and add no
# coverage the short solver tests lack); the rest is "unit".
#
# Label "slow_under_sanitizers": tests of the default set that take minutes under ASan
# (10-30 times their Release time) and exercise no code the remaining tests leave out. In
# the default Release set; the asan and tsan presets leave them out. Listed per folder
# (ecc_slow_under_sanitizers_<area>) by their full GoogleTest names.
#
# The coarse end-to-end case runs: about a second each in Release, 100-220 s each under
# ASan (measured with its use-after-scope checks, since turned off). slump-mini-2d stays
# (the whole run loop with its monitors and summary), as do CaseRunStop (37 s) and the
# case scenes.
set(ecc_slow_under_sanitizers_cases
    WorkabilityCases/CaseRunTest.RunsEndToEnd/slump_2d
    WorkabilityCases/CaseRunTest.RunsEndToEnd/slump_mini
    WorkabilityCases/CaseRunTest.RunsEndToEnd/slump
    WorkabilityCases/CaseRunTest.RunsEndToEnd/vfunnel
    WorkabilityCases/CaseRunTest.RunsEndToEnd/ubox
    WorkabilityCases/CaseRunTest.RunsEndToEnd/ubox_nobars
    WorkabilityCases/CaseRunTest.RunsEndToEnd/beam
    WorkabilityCases/CaseRunTest.RunsEndToEnd/beam_t30
    WorkabilityCases/CaseRunTest.RunsEndToEnd/beam_t50
    WorkabilityCases/CaseRunTest.RunsEndToEnd/beam_t100
    WorkabilityCases/CaseRunTest.RunsEndToEnd/slab_2d)
# The case-check fuzz: 126 scene builds by the engine, 13 s in Release (30 s beside other tests); it exercises the
# validation stage that the scene tests of tests/app (SceneValidationTest) cover too.
# The implicit pressure's restart: two hydrostatic-2d runs of 625 steps, 5 s in Release; the
# restart tests beside it cover the checkpoint path.
set(ecc_slow_under_sanitizers_app
    CaseCheckFuzz.EveryCaseBuildsOrRefusesInOneLineWritingNothing
    RestartCaseTest.ImplicitPressureColumnRestartsBitForBitTwoThreads)
# The implicit pressure's settled columns: 1.4 to 10 s each in Release (thousands of steps);
# its thread-identity test runs the same code at sixty steps.
set(ecc_slow_under_sanitizers_implicit
    ImplicitPressure.HydrostaticColumn2D
    ImplicitPressure.HydrostaticColumn3D
    CorrectedPressureGradient.HydrostaticColumn2D
    CorrectedPressureGradient.HydrostaticColumn3D
    CorrectedPressureGradient.HoldsAColumnPastTheSymmetricGradientsBound)

# gtest_discover_tests takes one value per property (a list of labels would be split into
# separate arguments), so the labels are set by a second ctest script, read after the one
# that adds the discovered tests and lists them in test_<area>_TESTS. A test's name there
# may end in its parameter ("<name>  # GetParam() = ..."): the slow tests match by prefix.
function(ecc_label_tests target labels slow_tests)
    set(_script [=[
if(DEFINED @target@_TESTS)
  set_tests_properties(${@target@_TESTS} PROPERTIES LABELS "@labels@")
]=])
    if(slow_tests)
        list(TRANSFORM slow_tests REPLACE "\\." "\\\\\\\\.")
        list(JOIN slow_tests "|" _alternatives)
        set(slow_regex "^(${_alternatives})( |$)")
        string(APPEND _script [=[
  foreach(_test IN LISTS @target@_TESTS)
    if(_test MATCHES "@slow_regex@")
      set_tests_properties("${_test}" PROPERTIES LABELS "@labels@;slow_under_sanitizers")
    endif()
  endforeach()
]=])
    endif()
    string(APPEND _script "endif()\n")
    string(CONFIGURE "${_script}" _script @ONLY)
    set(_file ${CMAKE_CURRENT_BINARY_DIR}/${target}_labels.cmake)
    file(WRITE ${_file} "${_script}")
    set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${_file})
endfunction()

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
    if(area STREQUAL "sweep" AND MPI_CXX_FOUND)
        target_compile_definitions(${_target} PRIVATE ECC_MPIEXEC="${MPIEXEC_EXECUTABLE}")
    endif()
    if(area STREQUAL "validation" OR area STREQUAL "verification")
        set(_labels ${area})
    else()
        set(_labels unit ${area})
    endif()
    gtest_discover_tests(${_target} DISCOVERY_TIMEOUT 60)
    ecc_label_tests(${_target} "${_labels}" "${ecc_slow_under_sanitizers_${area}}")
endfunction()

file(GLOB _areas LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(area IN LISTS _areas)
    if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${area})
        ecc_test_folder(${area})
    endif()
endforeach()
# Script-based performance checks (the instruction count, the dashboard in a browser).
add_subdirectory(perf)
