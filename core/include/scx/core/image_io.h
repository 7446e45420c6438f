#pragma once
// PNG output: 8-bit RGB and grey (through stb) and 16-bit grey (depth in millimetres), plus PFM float
// images.
// All written atomically.
#include <cstdint>
#include <string>
#include <vector>

namespace scx::core {

void writePngRgb(const std::string& path, int width, int height, const std::vector<uint8_t>& rgb);
void writePngGray8(const std::string& path, int width, int height, const std::vector<uint8_t>& v);
void writePngGray16(const std::string& path, int width, int height, const std::vector<uint16_t>& v);
// Portable float map, one channel, rows stored bottom-up as the format requires.
void writePfm(const std::string& path, int width, int height, const std::vector<float>& values);

struct Gray16Image {
  int width = 0;
  int height = 0;
  std::vector<uint16_t> values;
};
// Reads back what writePngGray16 writes (8-bit-free, non-interlaced 16-bit grey PNG).
Gray16Image readPngGray16(const std::string& path);

}  // namespace scx::core
