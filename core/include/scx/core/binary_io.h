#pragma once
// Little-endian binary files with a header and a trailing CRC-32, written atomically.
//
// Every scx binary file (ground-truth grids, map layers, recordings, dataset shards) is
//   magic (8 bytes) | version (uint32) | payload ... | crc32 of everything before it (uint32)
// BinaryReader::open verifies magic, version and checksum before any field is read, so a truncated,
// corrupted or foreign file is refused with an error naming the file and the problem.
#include <cstdint>
#include <cstring>
#include <string>
#include <type_traits>
#include <vector>

namespace scx::core {

class BinaryWriter {
 public:
  BinaryWriter(const std::string& magic, uint32_t version);

  template <class T>
  void write(const T& value) {
    static_assert(std::is_trivially_copyable_v<T>);
    append(&value, sizeof(T));
  }
  template <class T>
  void writeVector(const std::vector<T>& values) {
    write<uint64_t>(values.size());
    append(values.data(), values.size() * sizeof(T));
  }
  void writeString(const std::string& s);
  void append(const void* data, size_t bytes);

  // Appends the checksum and writes the file through a temporary name and a rename.
  void save(const std::string& path) const;
  const std::vector<uint8_t>& bytes() const { return buffer_; }

 private:
  std::vector<uint8_t> buffer_;
};

class BinaryReader {
 public:
  // Reads the whole file and checks magic, version and checksum; throws scx::Error otherwise.
  BinaryReader(const std::string& path, const std::string& magic, uint32_t version);

  template <class T>
  T read() {
    static_assert(std::is_trivially_copyable_v<T>);
    T value;
    extract(&value, sizeof(T));
    return value;
  }
  template <class T>
  std::vector<T> readVector(uint64_t max_elements = UINT64_MAX) {
    const auto n = read<uint64_t>();
    // n > remaining() / sizeof(T), not n * sizeof(T) > remaining(): the product wraps for n near 2^64.
    if (n > max_elements || n > remaining() / sizeof(T)) fail("vector length exceeds the file");
    std::vector<T> values(n);
    extract(values.data(), n * sizeof(T));
    return values;
  }
  std::string readString();
  void extract(void* out, size_t bytes);
  size_t remaining() const { return end_ - pos_; }
  // Throws unless every payload byte was consumed.
  void expectEnd() const;
  [[noreturn]] void fail(const std::string& problem) const;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::vector<uint8_t> buffer_;
  size_t pos_ = 0;
  size_t end_ = 0;  // payload end (before the checksum)
};

uint32_t crc32(const void* data, size_t bytes, uint32_t seed = 0);

}  // namespace scx::core
