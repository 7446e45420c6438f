#pragma once
// Little-endian fields appended to a byte buffer: the raw content of the viewer's files
// (viewer_outputs.h), before writeGzipFile.
#include <cstdint>
#include <cstring>
#include <vector>

namespace scx::experiments {

class ViewerBytes {
 public:
  template <class T>
  void put(const T& value) {
    append(&value, sizeof(T));
  }
  template <class T>
  void putAll(const std::vector<T>& values) {
    append(values.data(), values.size() * sizeof(T));
  }
  void append(const void* data, size_t n) {
    const size_t at = raw.size();
    raw.resize(at + n);
    if (n) std::memcpy(raw.data() + at, data, n);
  }
  std::vector<uint8_t> raw;
};

}  // namespace scx::experiments
