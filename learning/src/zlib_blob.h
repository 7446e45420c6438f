#pragma once
// zlib-compressed byte blobs of the recording format: raw size (uint64) | zlib stream.
#include <cstdint>
#include <string>
#include <vector>

namespace scx::learning {

std::vector<uint8_t> compressBlob(const std::vector<uint8_t>& raw);
// Throws scx::Error naming `context` unless the blob inflates to exactly `expected_size` bytes.
std::vector<uint8_t> decompressBlob(const std::vector<uint8_t>& blob, size_t expected_size, const std::string& context);

}  // namespace scx::learning
