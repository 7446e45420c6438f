#include "scx/core/binary_io.h"

#include <zlib.h>

#include "scx/core/error.h"
#include "scx/core/files.h"

namespace scx::core {

uint32_t crc32(const void* data, size_t bytes, uint32_t seed) {
  uLong crc = seed;
  const auto* p = static_cast<const Bytef*>(data);
  while (bytes > 0) {  // zlib takes uInt lengths
    const uInt chunk = static_cast<uInt>(std::min<size_t>(bytes, 1u << 30));
    crc = ::crc32(crc, p, chunk);
    p += chunk;
    bytes -= chunk;
  }
  return static_cast<uint32_t>(crc);
}

BinaryWriter::BinaryWriter(const std::string& magic, uint32_t version) {
  if (magic.size() != 8) throw Error("binary magic must have 8 characters: '" + magic + "'");
  append(magic.data(), 8);
  write(version);
}

void BinaryWriter::writeString(const std::string& s) {
  write<uint64_t>(s.size());
  append(s.data(), s.size());
}

void BinaryWriter::append(const void* data, size_t bytes) {
  if (bytes == 0) return;
  const size_t at = buffer_.size();
  buffer_.resize(at + bytes);
  std::memcpy(buffer_.data() + at, data, bytes);
}

void BinaryWriter::save(const std::string& path) const {
  // The checksum goes out as a second write of the same temporary file, so the buffer is not copied.
  const uint32_t crc = crc32(buffer_.data(), buffer_.size());
  writeFileAtomic(path, {{buffer_.data(), buffer_.size()}, {&crc, sizeof(crc)}});
}

BinaryReader::BinaryReader(const std::string& path, const std::string& magic, uint32_t version)
    : path_(path), buffer_(readFileBytes(path)) {
  if (buffer_.empty()) fail("file is empty");
  if (buffer_.size() < 8 + 4 + 4) fail("file is truncated (" + std::to_string(buffer_.size()) + " bytes)");
  if (std::memcmp(buffer_.data(), magic.data(), 8) != 0) fail("not a '" + magic + "' file (wrong magic)");
  end_ = buffer_.size() - 4;
  uint32_t stored;
  std::memcpy(&stored, buffer_.data() + end_, 4);
  pos_ = 8;
  const auto file_version = read<uint32_t>();
  if (file_version != version)
    fail("version " + std::to_string(file_version) + ", expected " + std::to_string(version));
  if (crc32(buffer_.data(), end_) != stored) fail("checksum mismatch (truncated or corrupted)");
}

std::string BinaryReader::readString() {
  const auto n = read<uint64_t>();
  if (n > remaining()) fail("string length exceeds the file");
  std::string s(reinterpret_cast<const char*>(buffer_.data() + pos_), n);
  pos_ += n;
  return s;
}

void BinaryReader::extract(void* out, size_t bytes) {
  if (bytes > remaining()) fail("unexpected end of data (truncated)");
  if (bytes == 0) return;  // `out` may be an empty vector's null data(), which memcpy must not get
  std::memcpy(out, buffer_.data() + pos_, bytes);
  pos_ += bytes;
}

void BinaryReader::expectEnd() const {
  if (pos_ != end_) fail(std::to_string(end_ - pos_) + " unexpected trailing bytes");
}

void BinaryReader::fail(const std::string& problem) const { throw Error(path_ + ": " + problem); }

}  // namespace scx::core
