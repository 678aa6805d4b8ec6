#include "viewer/png_image.hpp"

#include <zlib.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>

#include "common/error.hpp"
#include "common/files.hpp"

namespace ogmp::viewer {
namespace {

constexpr uint8_t kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};

uint32_t be32(const uint8_t* p) {
  return uint32_t(p[0]) << 24 | uint32_t(p[1]) << 16 | uint32_t(p[2]) << 8 | p[3];
}

void put32(std::string& out, uint32_t v) {
  for (int s = 24; s >= 0; s -= 8) out += char((v >> s) & 0xff);
}

void chunk(std::string& out, const char* type, const std::string& data) {
  put32(out, uint32_t(data.size()));
  std::string body(type, 4);
  body += data;
  out += body;
  put32(out, uint32_t(crc32(0, reinterpret_cast<const Bytef*>(body.data()), uInt(body.size()))));
}

int paeth(int a, int b, int c) {
  const int p = a + b - c, pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
  return pa <= pb && pa <= pc ? a : pb <= pc ? b : c;
}

}  // namespace

RgbImage decode_png(const std::string& bytes, const std::string& source) {
  auto fail = [&](const std::string& what) -> RgbImage {
    throw Error("PNG '" + source + "': " + what);
  };
  const auto* p = reinterpret_cast<const uint8_t*>(bytes.data());
  if (bytes.size() < 8 || std::memcmp(p, kSignature, 8) != 0) return fail("not a PNG file");
  size_t at = 8;
  int width = 0, height = 0, channels = 0;
  std::string idat;
  while (at + 12 <= bytes.size()) {
    const uint32_t len = be32(p + at);
    if (at + 12 + len > bytes.size()) return fail("truncated chunk");
    const std::string type(bytes.data() + at + 4, 4);
    const uint8_t* data = p + at + 8;
    if (type == "IHDR") {
      width = int(be32(data));
      height = int(be32(data + 4));
      const int depth = data[8], colour = data[9], interlace = data[12];
      if (depth != 8 || interlace != 0) return fail("only 8-bit, non-interlaced images are read");
      channels = colour == 0 ? 1 : colour == 2 ? 3 : colour == 4 ? 2 : colour == 6 ? 4 : 0;
      if (channels == 0) return fail("palette images are not read");
    } else if (type == "IDAT") {
      idat.append(reinterpret_cast<const char*>(data), len);
    } else if (type == "IEND") {
      break;
    }
    at += 12 + len;
  }
  if (width <= 0 || height <= 0) return fail("no image header");
  const size_t stride = size_t(width) * size_t(channels);
  std::vector<uint8_t> raw((stride + 1) * size_t(height));
  uLongf raw_len = uLongf(raw.size());
  if (uncompress(raw.data(), &raw_len, reinterpret_cast<const Bytef*>(idat.data()),
                 uLong(idat.size())) != Z_OK ||
      raw_len != raw.size()) {
    return fail("corrupt image data");
  }
  std::vector<uint8_t> prev(stride, 0), cur(stride);
  RgbImage img(width, height);
  for (int y = 0; y < height; ++y) {
    const uint8_t* row = &raw[size_t(y) * (stride + 1)];
    const int filter = row[0];
    for (size_t i = 0; i < stride; ++i) {
      const int a = i >= size_t(channels) ? cur[i - channels] : 0, b = prev[i],
                c = i >= size_t(channels) ? prev[i - channels] : 0;
      int v = row[i + 1];
      switch (filter) {
        case 0:
          break;
        case 1:
          v += a;
          break;
        case 2:
          v += b;
          break;
        case 3:
          v += (a + b) / 2;
          break;
        case 4:
          v += paeth(a, b, c);
          break;
        default:
          return fail("unknown filter " + std::to_string(filter));
      }
      cur[i] = uint8_t(v);
    }
    for (int x = 0; x < width; ++x) {
      const uint8_t* px = &cur[size_t(x) * size_t(channels)];
      uint8_t* out = img.at(x, y);
      if (channels <= 2) {
        out[0] = out[1] = out[2] = px[0];
      } else {
        out[0] = px[0], out[1] = px[1], out[2] = px[2];
      }
    }
    std::swap(prev, cur);
  }
  return img;
}

RgbImage read_png(const std::filesystem::path& path) {
  if (!std::filesystem::exists(path)) throw Error("PNG '" + path.string() + "' does not exist");
  return decode_png(read_file(path), path.string());
}

std::string encode_png(const RgbImage& img) {
  std::string raw;
  const size_t stride = size_t(img.width) * 3;
  raw.reserve((stride + 1) * size_t(img.height));
  for (int y = 0; y < img.height; ++y) {
    raw += char(0);  // filter: none
    raw.append(reinterpret_cast<const char*>(img.at(0, y)), stride);
  }
  uLongf len = compressBound(uLong(raw.size()));
  std::string z(len, '\0');
  if (compress2(reinterpret_cast<Bytef*>(z.data()), &len,
                reinterpret_cast<const Bytef*>(raw.data()), uLong(raw.size()), 6) != Z_OK) {
    throw Error("PNG: compression failed");
  }
  z.resize(len);
  std::string out(reinterpret_cast<const char*>(kSignature), 8), ihdr;
  put32(ihdr, uint32_t(img.width));
  put32(ihdr, uint32_t(img.height));
  ihdr += std::string("\x08\x02\x00\x00\x00", 5);  // 8-bit RGB, deflate, no interlace
  chunk(out, "IHDR", ihdr);
  chunk(out, "IDAT", z);
  chunk(out, "IEND", "");
  return out;
}

void write_png(const std::filesystem::path& path, const RgbImage& image) {
  write_file_atomic(path, encode_png(image));
}

RgbImage side_by_side(const std::vector<RgbImage>& images, int gap, uint8_t background) {
  int width = 0, height = 0;
  for (const auto& im : images) {
    width += im.width;
    height = std::max(height, im.height);
  }
  if (!images.empty()) width += gap * int(images.size() - 1);
  RgbImage out(width, height, background);
  int x0 = 0;
  for (const auto& im : images) {
    for (int y = 0; y < im.height; ++y)
      std::memcpy(out.at(x0, y), im.at(0, y), size_t(im.width) * 3);
    x0 += im.width + gap;
  }
  return out;
}

}  // namespace ogmp::viewer
