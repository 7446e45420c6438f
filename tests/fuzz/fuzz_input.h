#pragma once
// What the fuzz targets share: the input as a file (the readers take paths) and checksum repair for
// the checksummed binary formats.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <unistd.h>

#include "scx/core/binary_io.h"
#include "scx/core/files.h"

namespace scx::fuzz {

// The input written to <tmp>/scx_fuzz_<pid>/<name>.
inline std::string inputFile(const std::string& name, const uint8_t* data, size_t size) {
  static const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("scx_fuzz_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string path = (dir / name).string();
  core::writeFileAtomic(path, data, size);
  return path;
}

// Checksummed files (core/binary_io.h): an input whose first byte is odd has its remaining bytes
// written with their correct CRC-32 appended, so that mutations reach the fields behind the checksum;
// an even first byte writes the remaining bytes as they are (the checksum check itself).
inline std::string checksummedInputFile(const std::string& name, const uint8_t* data, size_t size) {
  if (size == 0) return inputFile(name, data, 0);
  std::vector<uint8_t> bytes(data + 1, data + size);
  if (data[0] & 1) {
    const uint32_t crc = core::crc32(bytes.data(), bytes.size());
    const auto* c = reinterpret_cast<const uint8_t*>(&crc);
    bytes.insert(bytes.end(), c, c + sizeof(crc));
  }
  return inputFile(name, bytes.data(), bytes.size());
}

}  // namespace scx::fuzz
