#pragma once
// A small PNG codec (zlib for the compression): enough to read the browser's screenshots
// (8-bit grey, RGB or RGBA, any filter, not interlaced) and to write RGB images.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace ogmp::viewer {

struct RgbImage {
  int width = 0, height = 0;
  std::vector<uint8_t> rgb;  // row-major, 3 bytes per pixel

  RgbImage() = default;
  RgbImage(int w, int h, uint8_t fill = 255)
      : width(w), height(h), rgb(size_t(w) * size_t(h) * 3, fill) {}
  uint8_t* at(int x, int y) { return &rgb[(size_t(y) * size_t(width) + size_t(x)) * 3]; }
  const uint8_t* at(int x, int y) const {
    return &rgb[(size_t(y) * size_t(width) + size_t(x)) * 3];
  }
};

// Throws ogmp::Error naming `source` on anything it cannot read.
RgbImage decode_png(const std::string& bytes, const std::string& source);
RgbImage read_png(const std::filesystem::path& path);
std::string encode_png(const RgbImage& image);
void write_png(const std::filesystem::path& path, const RgbImage& image);

// Images side by side, top-aligned, `gap` pixels of `background` between them.
RgbImage side_by_side(const std::vector<RgbImage>& images, int gap, uint8_t background = 255);

}  // namespace ogmp::viewer
