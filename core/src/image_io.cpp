#include "scx/core/image_io.h"

#include <cstring>

#include <stb_image.h>
#include <stb_image_write.h>
#include <zlib.h>

#include "scx/core/binary_io.h"
#include "scx/core/error.h"
#include "scx/core/files.h"

namespace scx::core {
namespace {

void appendBigEndian(std::vector<uint8_t>& out, uint32_t v) {
  for (int s = 24; s >= 0; s -= 8) out.push_back(static_cast<uint8_t>(v >> s));
}

void appendChunk(std::vector<uint8_t>& out, const char* type, const std::vector<uint8_t>& data) {
  appendBigEndian(out, static_cast<uint32_t>(data.size()));
  const size_t start = out.size();
  out.insert(out.end(), type, type + 4);
  out.insert(out.end(), data.begin(), data.end());
  appendBigEndian(out, crc32(out.data() + start, out.size() - start));
}

void checkSize(const std::string& path, int width, int height, size_t have, size_t channels) {
  if (width <= 0 || height <= 0 || have != static_cast<size_t>(width) * height * channels)
    throw Error(path + ": image buffer does not match " + std::to_string(width) + "x" + std::to_string(height));
}

}  // namespace

namespace {

void writePng8(const std::string& path, int width, int height, const std::vector<uint8_t>& pixels, int channels) {
  checkSize(path, width, height, pixels.size(), channels);
  std::vector<uint8_t> png;
  auto sink = [](void* ctx, void* data, int size) {
    auto* v = static_cast<std::vector<uint8_t>*>(ctx);
    v->insert(v->end(), static_cast<uint8_t*>(data), static_cast<uint8_t*>(data) + size);
  };
  if (!stbi_write_png_to_func(sink, &png, width, height, channels, pixels.data(), width * channels))
    throw Error(path + ": PNG encoding failed");
  writeFileAtomic(path, png.data(), png.size());
}

}  // namespace

void writePngRgb(const std::string& path, int width, int height, const std::vector<uint8_t>& rgb) {
  writePng8(path, width, height, rgb, 3);
}

void writePngGray8(const std::string& path, int width, int height, const std::vector<uint8_t>& v) {
  writePng8(path, width, height, v, 1);
}

// stb writes 8-bit PNGs only; a 16-bit grey PNG is a few chunks around one zlib stream.
void writePngGray16(const std::string& path, int width, int height, const std::vector<uint16_t>& v) {
  checkSize(path, width, height, v.size(), 1);
  std::vector<uint8_t> raw;
  raw.reserve(static_cast<size_t>(height) * (1 + 2 * width));
  for (int y = 0; y < height; ++y) {
    raw.push_back(0);  // filter: none
    for (int x = 0; x < width; ++x) {
      const uint16_t s = v[static_cast<size_t>(y) * width + x];
      raw.push_back(static_cast<uint8_t>(s >> 8));
      raw.push_back(static_cast<uint8_t>(s & 0xff));
    }
  }
  uLongf packed_size = compressBound(raw.size());
  std::vector<uint8_t> packed(packed_size);
  if (compress2(packed.data(), &packed_size, raw.data(), raw.size(), 6) != Z_OK)
    throw Error(path + ": zlib compression failed");
  packed.resize(packed_size);

  std::vector<uint8_t> png = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  std::vector<uint8_t> header;
  appendBigEndian(header, static_cast<uint32_t>(width));
  appendBigEndian(header, static_cast<uint32_t>(height));
  header.insert(header.end(), {16, 0, 0, 0, 0});  // bit depth 16, grey, deflate, no filter, no interlace
  appendChunk(png, "IHDR", header);
  appendChunk(png, "IDAT", packed);
  appendChunk(png, "IEND", {});
  writeFileAtomic(path, png.data(), png.size());
}

void writePfm(const std::string& path, int width, int height, const std::vector<float>& values) {
  checkSize(path, width, height, values.size(), 1);
  const std::string header = "Pf\n" + std::to_string(width) + " " + std::to_string(height) + "\n-1.0\n";
  std::vector<uint8_t> out(header.begin(), header.end());
  out.reserve(out.size() + values.size() * 4);
  for (int y = height - 1; y >= 0; --y) {
    const auto* row = reinterpret_cast<const uint8_t*>(&values[static_cast<size_t>(y) * width]);
    out.insert(out.end(), row, row + 4 * static_cast<size_t>(width));
  }
  writeFileAtomic(path, out.data(), out.size());
}

Gray16Image readPngGray16(const std::string& path) {
  const auto bytes = readFileBytes(path);
  int w = 0, h = 0, channels = 0;
  stbi_us* data = stbi_load_16_from_memory(bytes.data(), static_cast<int>(bytes.size()), &w, &h, &channels, 1);
  if (!data) throw Error(path + ": not a readable PNG: " + stbi_failure_reason());
  Gray16Image image{w, h, std::vector<uint16_t>(data, data + static_cast<size_t>(w) * h)};
  stbi_image_free(data);
  return image;
}

}  // namespace scx::core
