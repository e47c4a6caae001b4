// pareto.csv read back (errors name file, column and line) and the `--rows` selection: all,
// selected, index lists, spread:K (even in arc length along the front, always with the selected
// design).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <unistd.h>

#include <vca/common/error.hpp>
#include <vca/design/pareto_csv.hpp>

using namespace vca::design;
namespace fs = std::filesystem;

namespace {

const char* header =
    "B_g_T,J_A_per_mm2,l_m_mm,l_mm,r_mm,g_mm,r_m_mm,F_N,P_W,i_w_A,V_V,R_ohm,g6_P_minus_P_max_W,"
    "g7_r_m_minus_r_mm,g7_minus_r_m_mm,g8_c_minus_g_mm,violation,Phi_Wb,x1_mm,x2_mm,x3_mm,R_A_mm,L_A_mm,selected\n";
const char* row0 = "1.5,6.5,20,3,20,5,20,15,20,4,9,2,-20,0,-20,-3,0,0.0016,8.7,5.9,45,30.9,76.7,0\n";
const char* row1 = "1.5,6.1,25,2,9,11,9,15,30,5,8,1.5,-10,0,-9,-9,0,0.0003,3.9,1.1,40,21.1,71,1\n";

fs::path write(const std::string& name, const std::string& text) {
  const fs::path p = fs::path(::testing::TempDir()) / (name + "_" + std::to_string(::getpid()) + ".csv");
  std::ofstream(p) << text;
  return p;
}

vca::common::InputError read_error(const std::string& name, const std::string& text) {
  const auto p = write(name, text);
  try {
    read_pareto_csv(p);
  } catch (const vca::common::InputError& e) {
    EXPECT_EQ(e.file(), p.string());
    fs::remove(p);
    return e;
  }
  ADD_FAILURE() << "no InputError for " << name;
  return vca::common::InputError("", "", 0, "none");
}

vca::common::InputError rows_error(const std::string& spec, std::size_t n, std::size_t sel) {
  try {
    select_rows(spec, n, sel);
  } catch (const vca::common::InputError& e) {
    EXPECT_EQ(e.key(), "--rows") << spec;
    return e;
  }
  ADD_FAILURE() << "no InputError for --rows " << spec;
  return vca::common::InputError("", "", 0, "none");
}

}  // namespace

TEST(ParetoCsv, ReadsRowsInSi) {
  const auto p = write("ok", std::string("# written by vca optimize\n") + header + row0 + "\n" + row1);
  const auto rows = read_pareto_csv(p);
  fs::remove(p);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].index, 0u);
  EXPECT_EQ(rows[0].line, 3);
  EXPECT_EQ(rows[1].line, 5);  // blank line 4 skipped
  EXPECT_DOUBLE_EQ(rows[1].r, 9e-3);
  EXPECT_DOUBLE_EQ(rows[1].g, 11e-3);
  EXPECT_DOUBLE_EQ(rows[1].l, 2e-3);
  EXPECT_DOUBLE_EQ(rows[1].J, 6.1e6);
  EXPECT_DOUBLE_EQ(rows[1].B_g, 1.5);
  EXPECT_DOUBLE_EQ(rows[1].P, 30);
  EXPECT_DOUBLE_EQ(rows[0].x3, 45e-3);
  EXPECT_FALSE(rows[0].selected);
  EXPECT_TRUE(rows[1].selected);
  EXPECT_EQ(selected_row(rows), 1u);
  const auto geo = rows[0].geometry();
  EXPECT_DOUBLE_EQ(geo.l_m, 20e-3);
  EXPECT_DOUBLE_EQ(geo.J, 6.5e6);
  EXPECT_EQ(select_rows("selected", rows), std::vector<std::size_t>{1});
}

TEST(ParetoCsv, ErrorsNameFileColumnAndLine) {
  // A missing column: named, at the header's line.
  std::string h = header;
  h.replace(h.find("x2_mm,"), 6, "");
  std::string r0 = row0;
  r0.erase(r0.find("5.9,"), 4);
  auto e = read_error("missing", "# comment\n" + h + r0);
  EXPECT_EQ(e.key(), "x2_mm");
  EXPECT_EQ(e.line(), 2);
  // A bad number: its column and line.
  std::string bad = row1;
  bad.replace(bad.find("11,"), 2, "abc");
  e = read_error("bad", std::string(header) + row0 + bad);
  EXPECT_EQ(e.key(), "g_mm");
  EXPECT_EQ(e.line(), 3);
  // A non-positive length.
  std::string neg = row0;
  neg.replace(0, 12, "1.5,6.5,20,0");  // l_mm = 0
  e = read_error("neg", std::string(header) + neg);
  EXPECT_EQ(e.key(), "l_mm");
  EXPECT_EQ(e.line(), 2);
  // Two selected rows.
  e = read_error("two", std::string(header) + row1 + row1);
  EXPECT_EQ(e.key(), "selected");
  EXPECT_EQ(e.line(), 3);
  // selected not 0/1.
  std::string sel = row0;
  sel.replace(sel.rfind(",0\n"), 3, ",2\n");
  e = read_error("sel", std::string(header) + sel);
  EXPECT_EQ(e.key(), "selected");
  // A missing file.
  EXPECT_THROW(read_pareto_csv("/nonexistent/pareto.csv"), vca::common::InputError);
  // An empty table is fine; nothing selected.
  const auto p = write("empty", header);
  EXPECT_TRUE(read_pareto_csv(p).empty());
  fs::remove(p);
}

TEST(SelectRows, AllSelectedAndIndices) {
  EXPECT_EQ(select_rows("all", 4, 2), (std::vector<std::size_t>{0, 1, 2, 3}));
  EXPECT_EQ(select_rows("selected", 4, 2), (std::vector<std::size_t>{2}));
  EXPECT_EQ(select_rows("3,1, 0", 4, 2), (std::vector<std::size_t>{0, 1, 3}));  // sorted
  EXPECT_EQ(select_rows(" 2 ", 4, 2), (std::vector<std::size_t>{2}));
  EXPECT_NE(std::string(rows_error("4", 4, 2).what()).find("row 4 does not exist"), std::string::npos);
  EXPECT_NE(std::string(rows_error("1,2,1", 4, 2).what()).find("row 1 is given twice"), std::string::npos);
  rows_error("1,x", 4, 2);
  rows_error("-1", 4, 2);
  rows_error("1,", 4, 2);
  rows_error("1,,2", 4, 2);
  rows_error("", 4, 2);
  rows_error("everything", 4, 2);
  EXPECT_NE(std::string(rows_error("selected", 4, 4).what()).find("no row"), std::string::npos);
  rows_error("spread:0", 4, 2);
  rows_error("spread:", 4, 2);
  rows_error("spread:two", 4, 2);
}

TEST(SelectRows, SpreadByIndex) {
  // No objectives: even in index. Targets 0, 5, 10; the selected row 3 replaces the nearest (5).
  EXPECT_EQ(select_rows("spread:3", 11, 11), (std::vector<std::size_t>{0, 5, 10}));
  EXPECT_EQ(select_rows("spread:3", 11, 3), (std::vector<std::size_t>{0, 3, 10}));
  EXPECT_EQ(select_rows("spread:1", 11, 7), (std::vector<std::size_t>{7}));
  EXPECT_EQ(select_rows("spread:11", 11, 3).size(), 11u);
  EXPECT_EQ(select_rows("spread:50", 11, 3).size(), 11u);
  for (std::size_t n : {5u, 24u, 100u, 301u})
    for (std::size_t K : {2u, 3u, 7u, 24u})
      for (std::size_t sel : {std::size_t{0}, n / 3, n - 1, n}) {
        const auto v = select_rows("spread:" + std::to_string(K), n, sel);
        EXPECT_EQ(v.size(), std::min(K, n));
        EXPECT_TRUE(std::is_sorted(v.begin(), v.end()));
        EXPECT_EQ(std::set<std::size_t>(v.begin(), v.end()).size(), v.size());
        if (sel < n) {
          EXPECT_TRUE(std::find(v.begin(), v.end(), sel) != v.end());
        }
        if (K >= 3 && K < n && sel == n) {
          EXPECT_EQ(v.front(), 0u);
          EXPECT_EQ(v.back(), n - 1);
        }
      }
}

TEST(SelectRows, SpreadCoversANoisyFront) {
  // A front like NSGA-II's: sorted by g, r = r_m falling, with row-to-row noise in r and r_m
  // (the paper's pareto.csv reverses r 520 times in 918 rows). A spread must cover it evenly:
  // every row lies within the smallest distance between the chosen designs that are not seeds
  // (greedy maximin), the ends and the selected row are in, and the chosen g's are not crowded
  // where the noise is.
  const std::size_t n = 400;
  auto front = [&](double noise_amp) {
    std::vector<double> f;
    for (std::size_t i = 0; i < n; ++i) {
      const double g = 2.5e-3 + 30e-3 * static_cast<double>(i) / static_cast<double>(n - 1);
      const double noise = (i % 2 ? 1.0 : -1.0) * (g < 4e-3 ? noise_amp : 0.0);
      const double r = 1e-6 / (g - 2e-3) + 4e-3 + noise;  // 6 mm at g = 2.5 mm, 4 mm far out
      f.insert(f.end(), {r, g, r - 0.5 * noise});
    }
    return f;
  };
  const auto f = front(0.1e-3);
  const auto clean = front(0.0);
  const std::size_t sel = 250;
  for (std::size_t K : {6u, 12u, 24u}) {
    const auto v = select_rows("spread:" + std::to_string(K), n, sel, f);
    ASSERT_EQ(v.size(), K);
    EXPECT_TRUE(std::is_sorted(v.begin(), v.end()));
    EXPECT_EQ(std::set<std::size_t>(v.begin(), v.end()).size(), K);
    EXPECT_EQ(v.front(), 0u);
    EXPECT_EQ(v.back(), n - 1);
    EXPECT_TRUE(std::find(v.begin(), v.end(), sel) != v.end());
    double span[3];
    for (std::size_t k = 0; k < 3; ++k) {
      double lo = 1e9, hi = -1e9;
      for (std::size_t i = 0; i < n; ++i) lo = std::min(lo, f[3 * i + k]), hi = std::max(hi, f[3 * i + k]);
      span[k] = hi - lo;
    }
    auto d = [&](std::size_t i, std::size_t j) {
      double d2 = 0;
      for (std::size_t k = 0; k < 3; ++k) d2 += std::pow((f[3 * i + k] - f[3 * j + k]) / span[k], 2);
      return std::sqrt(d2);
    };
    double cover = 0;  // largest distance of a row to the chosen set
    for (std::size_t i = 0; i < n; ++i) {
      double m = 1e9;
      for (std::size_t c : v) m = std::min(m, d(i, c));
      cover = std::max(cover, m);
    }
    double sep = 1e9;  // smallest distance between chosen designs, seed pairs excluded
    auto seed = [&](std::size_t c) { return c == sel || c == 0 || c == n - 1; };
    for (std::size_t a : v)
      for (std::size_t b : v)
        if (a < b && !(seed(a) && seed(b))) sep = std::min(sep, d(a, b));
    EXPECT_LE(cover, sep * (1 + 1e-12)) << K;
    // The noise (in g < 4 mm) draws at most two more designs there than on the clean front (arc
    // length along the rows would put 16 of 24 there against 10 on the clean front).
    auto in_noise = [&](const std::vector<std::size_t>& w) {
      return std::count_if(w.begin(), w.end(), [&](std::size_t i) { return f[3 * i + 1] < 4e-3; });
    };
    const auto w = select_rows("spread:" + std::to_string(K), n, sel, clean);
    EXPECT_LE(in_noise(v), in_noise(w) + 2) << K << " " << in_noise(v) << " " << in_noise(w);
  }
}
