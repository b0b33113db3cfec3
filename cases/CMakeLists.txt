# The built-in cases. An OBJECT library, so that every case's self-registration
# object is linked into each program that uses the cases (a static archive would
# let the linker drop them).
file(GLOB ECC_CASE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(ecc_cases OBJECT ${ECC_CASE_SOURCES})
target_include_directories(ecc_cases PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(ecc_cases PUBLIC ecc PRIVATE ecc_options)
