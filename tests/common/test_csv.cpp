#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include <vca/common/csv.hpp>
#include <vca/common/error.hpp>

TEST(Csv, RoundTripKeepsTenDigits) {
  vca::common::CsvTable t;
  t.columns = {"x_mm", "F_N"};
  t.rows = {{0.0, 15.123456789}, {0.5, -1e-7}};
  const std::string path = ::testing::TempDir() + "/t.csv";
  {
    std::ofstream o(path);
    vca::common::write_csv(o, t);
  }
  const auto r = vca::common::read_csv(path);
  ASSERT_EQ(r.columns, t.columns);
  ASSERT_EQ(r.rows.size(), 2u);
  EXPECT_NEAR(r.rows[0][1], 15.123456789, 15.123456789 * 1e-9);  // 10 significant digits
  EXPECT_DOUBLE_EQ(r.rows[1][1], -1e-7);
  EXPECT_EQ(r.values("F_N", path).size(), 2u);
  EXPECT_THROW(r.values("L_mH", path), vca::common::InputError);
}

TEST(Csv, CommentsSkippedAndBadCellsLocated) {
  const std::string path = ::testing::TempDir() + "/bad.csv";
  {
    std::ofstream o(path);
    o << "# comment\nH_A_per_m,B_T\n0,0\n10,abc\n";
  }
  try {
    vca::common::read_csv(path);
    FAIL();
  } catch (const vca::common::InputError& e) {
    EXPECT_EQ(e.line(), 4);
    EXPECT_EQ(e.key(), "B_T");
  }
}
