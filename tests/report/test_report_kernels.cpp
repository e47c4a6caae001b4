// The byte-level kernels of vca_report against published test vectors.
#include <gtest/gtest.h>

#include <string>

#include <vca/common/error.hpp>
#include <vca/raster/png.hpp>
#include <vca/report/sha256.hpp>

#include "html.hpp"

using namespace vca::report;

TEST(Sha256, FipsExamples) {
  // FIPS 180-2 appendix B.1-B.3 (one block, two blocks, a million 'a').
  EXPECT_EQ(sha256_hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(sha256_hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  EXPECT_EQ(sha256_hex(std::string(1000000, 'a')), "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
  EXPECT_EQ(sha256_hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  // 55 and 56 bytes: the padding fits in one block / needs a second.
  EXPECT_EQ(sha256_hex(std::string(55, 'a')), "9f4390f8d30c2dd92ec9f095b65e2b9ae9b0a925a5258e241c9f1e910f734318");
  EXPECT_EQ(sha256_hex(std::string(56, 'a')), "b35439a4ac6f0948b6d6f9e3c6af0f5f590ce20f1bde7090ef7970686ec6738a");
}

TEST(Sha256, UnreadableFileIsInputError) {
  EXPECT_THROW(sha256_file("/nonexistent/case.toml"), vca::common::InputError);
}

TEST(Base64, Rfc4648Vectors) {
  // RFC 4648 section 10.
  EXPECT_EQ(html::base64(""), "");
  EXPECT_EQ(html::base64("f"), "Zg==");
  EXPECT_EQ(html::base64("fo"), "Zm8=");
  EXPECT_EQ(html::base64("foo"), "Zm9v");
  EXPECT_EQ(html::base64("foob"), "Zm9vYg==");
  EXPECT_EQ(html::base64("fooba"), "Zm9vYmE=");
  EXPECT_EQ(html::base64("foobar"), "Zm9vYmFy");
  EXPECT_EQ(html::base64(std::string("\xff\xfe\x00", 3)), "//4A");
}

TEST(PngSize, ReadsTheHeaderOfAnEncodedImage) {
  const vca::raster::Image img(123, 45);
  const auto bytes = vca::raster::encode_png(img);
  const auto size = html::png_size(std::string(bytes.begin(), bytes.end()));
  ASSERT_TRUE(size);
  EXPECT_EQ(size->width, 123);
  EXPECT_EQ(size->height, 45);
  EXPECT_FALSE(html::png_size("GIF89a not a png at all, long enough"));
}

TEST(Html, EscapesAndNumbers) {
  EXPECT_EQ(html::esc("a<b & \"c\">"), "a&lt;b &amp; &quot;c&quot;&gt;");
  EXPECT_EQ(html::num(10.47649506283686), "10.48");
  EXPECT_EQ(html::num(0.05967031249999965, 3), "0.0597");
  EXPECT_EQ(html::num(-675.373406579478), "-675.4");
  EXPECT_EQ(html::num(1.2e-8), "1.200e-08");
  EXPECT_EQ(html::num(std::nan("")), "n/a");
  EXPECT_EQ(html::num(15.0), "15");  // whole numbers as written
  EXPECT_EQ(html::num(-710.0), "-710");
  const nlohmann::json j = {{"a", {{"b", {1, 2.5}}}}, {"s", "x<y"}, {"n", nullptr}, {"t", true}};
  EXPECT_EQ(html::num(html::at(j, "/a/b/1")), "2.5");  // trailing zeros dropped
  EXPECT_EQ(html::num(0.1), "0.1");
  EXPECT_EQ(html::num(-0.57912), "-0.5791");
  EXPECT_EQ(html::num(html::at(j, "/a/b/0")), "1");
  EXPECT_EQ(html::at(j, "/a/b/2"), nullptr);
  EXPECT_EQ(html::at(j, "/a/c"), nullptr);
  EXPECT_EQ(html::at(j, "/s/x"), nullptr);
  EXPECT_EQ(html::num(html::at(j, "/s")), "x&lt;y");
  EXPECT_EQ(html::num(html::at(j, "/n")), "n/a");
  EXPECT_EQ(html::num(html::at(j, "/t")), "yes");
}
