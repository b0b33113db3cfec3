// The long fuzz of the validation stage (issue 35): as tests/app/test_case_check_fuzz.cpp,
// with more inputs per case and in-range values over each key's whole range: 420 inputs,
// 85 s in Release (a range's upper end, a 100 m mould, builds for tens of seconds).
#include "app/case_check_fuzz.hpp"

namespace {

TEST(CaseCheckFuzzLong, EveryCaseOverWholeRanges) {
    const int tried =
        ecc::test::fuzz_case_checks({.inputs_per_case = 20, .seed = 3535, .whole_range = true});
    EXPECT_EQ(tried, 20 * static_cast<int>(ecc::CaseRegistry::instance().cases().size()));
}

} // namespace
