// The PNG codec: an image survives encode + decode; a hand-made file with the Sub and Up
// filters decodes to the pixels worked out by hand; bad bytes are refused.
#include "viewer/png_image.hpp"

#include <zlib.h>

#include <catch2/catch.hpp>

#include "common/error.hpp"

using namespace ogmp;
using Catch::Matchers::Contains;

namespace {

void put32(std::string& s, uint32_t v) {
  for (int k = 24; k >= 0; k -= 8) s += char((v >> k) & 0xff);
}

void chunk(std::string& out, const char* type, const std::string& data) {
  put32(out, uint32_t(data.size()));
  const std::string body = std::string(type, 4) + data;
  out += body;
  put32(out, uint32_t(crc32(0, reinterpret_cast<const Bytef*>(body.data()), uInt(body.size()))));
}

}  // namespace

TEST_CASE("PNG: encode then decode gives the same pixels", "[viewer][png]") {
  viewer::RgbImage img(5, 3);
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 5; ++x) {
      uint8_t* p = img.at(x, y);
      p[0] = uint8_t(40 * x), p[1] = uint8_t(80 * y), p[2] = uint8_t(7 * x * y + 1);
    }
  const viewer::RgbImage back = viewer::decode_png(viewer::encode_png(img), "roundtrip");
  CHECK(back.width == 5);
  CHECK(back.height == 3);
  CHECK(back.rgb == img.rgb);
}

TEST_CASE("PNG: Sub and Up filters of an RGBA file decode as worked out by hand", "[viewer][png]") {
  // 2 x 2 RGBA. Row 0, Sub: raw (10,20,30,255) (5,5,5,0) -> pixels (10,20,30) (15,25,35).
  // Row 1, Up: raw (1,1,1,0) (2,2,2,0) -> pixels (11,21,31) (17,27,37).
  const std::string raw(
      "\x01\x0a\x14\x1e\xff\x05\x05\x05\x00"
      "\x02\x01\x01\x01\x00\x02\x02\x02\x00",
      18);
  uLongf len = compressBound(uLong(raw.size()));
  std::string z(len, '\0');
  REQUIRE(compress(reinterpret_cast<Bytef*>(z.data()), &len,
                   reinterpret_cast<const Bytef*>(raw.data()), uLong(raw.size())) == Z_OK);
  z.resize(len);
  std::string png("\x89PNG\r\n\x1a\n", 8), ihdr;
  put32(ihdr, 2);
  put32(ihdr, 2);
  ihdr += std::string("\x08\x06\x00\x00\x00", 5);
  chunk(png, "IHDR", ihdr);
  chunk(png, "IDAT", z);
  chunk(png, "IEND", "");
  const viewer::RgbImage img = viewer::decode_png(png, "hand-made");
  const std::vector<uint8_t> expected = {10, 20, 30, 15, 25, 35, 11, 21, 31, 17, 27, 37};
  CHECK(img.rgb == expected);
}

TEST_CASE("PNG: side by side and bad input", "[viewer][png][bad_input]") {
  const viewer::RgbImage a(2, 2, 0), b(3, 1, 100);
  const viewer::RgbImage s = viewer::side_by_side({a, b}, 1, 255);
  CHECK(s.width == 6);
  CHECK(s.height == 2);
  CHECK(s.at(0, 0)[0] == 0);
  CHECK(s.at(2, 0)[0] == 255);  // the gap
  CHECK(s.at(3, 0)[0] == 100);
  CHECK(s.at(3, 1)[0] == 255);  // below the shorter image
  CHECK_THROWS_WITH(viewer::decode_png("GIF89a", "x.png"),
                    Contains("x.png") && Contains("not a PNG"));
}
