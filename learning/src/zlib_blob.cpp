#include "zlib_blob.h"

#include <cstring>

#include <zlib.h>

#include "scx/core/error.h"

namespace scx::learning {

std::vector<uint8_t> compressBlob(const std::vector<uint8_t>& raw) {
  const uint64_t raw_size = raw.size();
  uLongf stream_size = compressBound(static_cast<uLong>(raw.size()));
  std::vector<uint8_t> blob(sizeof(raw_size) + stream_size);
  std::memcpy(blob.data(), &raw_size, sizeof(raw_size));
  if (compress2(blob.data() + sizeof(raw_size), &stream_size, raw.data(), static_cast<uLong>(raw.size()),
                Z_DEFAULT_COMPRESSION) != Z_OK)
    throw Error("zlib: compression failed");
  blob.resize(sizeof(raw_size) + stream_size);
  return blob;
}

std::vector<uint8_t> decompressBlob(const std::vector<uint8_t>& blob, size_t expected_size,
                                    const std::string& context) {
  uint64_t raw_size = 0;
  if (blob.size() < sizeof(raw_size)) throw Error(context + ": compressed block is truncated");
  std::memcpy(&raw_size, blob.data(), sizeof(raw_size));
  if (raw_size != expected_size)
    throw Error(context + ": compressed block holds " + std::to_string(raw_size) + " bytes, expected " +
                std::to_string(expected_size));
  std::vector<uint8_t> raw(expected_size);
  uLongf out_size = static_cast<uLongf>(expected_size);
  if (uncompress(raw.data(), &out_size, blob.data() + sizeof(raw_size),
                 static_cast<uLong>(blob.size() - sizeof(raw_size))) != Z_OK ||
      out_size != expected_size)
    throw Error(context + ": compressed block is corrupted");
  return raw;
}

}  // namespace scx::learning
