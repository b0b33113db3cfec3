// The short fuzz of the validation stage (issue 35): every case, random in-range and
// out-of-range --set values, built with --check: exit 0 or 2, nothing written
// (app/case_check_fuzz.hpp). The longer one is tests/validation/test_case_check_fuzz_long.cpp.
#include "app/case_check_fuzz.hpp"

namespace {

TEST(CaseCheckFuzz, EveryCaseBuildsOrRefusesInOneLineWritingNothing) {
    const int tried = ecc::test::fuzz_case_checks({.inputs_per_case = 6, .seed = 35});
    EXPECT_EQ(tried, 6 * static_cast<int>(ecc::CaseRegistry::instance().cases().size()));
}

} // namespace
