// Strict list options of the command line (issue 13): `--currents nan|inf|1,,2` were accepted by
// CLI11's delimiter while `[sweep] currents_A` rejected the same values.
#include <gtest/gtest.h>

#include <cmath>

#include <vca/common/error.hpp>

#include "parse_options.hpp"

using vca::app::check_positive_option;
using vca::app::parse_number_list;

TEST(ParseOptions, NumberListAcceptsFiniteNumbers) {
  const auto v = parse_number_list(" 1, 2.5 ,-3e-1", "--currents");
  ASSERT_EQ(v.size(), 3u);
  EXPECT_EQ(v[0], 1.0);
  EXPECT_EQ(v[1], 2.5);
  EXPECT_EQ(v[2], -0.3);
}

TEST(ParseOptions, NumberListRejectsNonFiniteEmptyAndGarbage) {
  for (const char* bad : {"nan", "inf", "-inf", "1,,2", "1,", ",1", "", "1;2", "1e999", "0x", "abc"}) {
    try {
      parse_number_list(bad, "--currents");
      ADD_FAILURE() << "accepted '" << bad << "'";
    } catch (const vca::common::InputError& e) {
      EXPECT_EQ(e.key(), "--currents") << e.what();
    }
  }
}

TEST(ParseOptions, PositiveOptionRejectsZeroNegativeAndNan) {
  for (double v : {0.0, -1.7, std::nan(""), HUGE_VAL}) EXPECT_THROW(check_positive_option(v, "--gain-A-per-V", "A/V"), vca::common::InputError) << v;
  EXPECT_NO_THROW(check_positive_option(1.2, "--gain-A-per-V", "A/V"));
}
