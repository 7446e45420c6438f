#include "point_cloud_file.h"

#include <cmath>
#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <sstream>

#include "scx/core/error.h"
#include "scx/core/files.h"

namespace scx::sim::detail {
namespace {

struct Field {
  std::string name;
  int size = 4;
  char type = 'F';
  int count = 1;
  size_t offset = 0;  // bytes into one point (binary) or value index (ascii)
};

// LZF decompression (PCL's binary_compressed).
std::vector<uint8_t> lzfDecompress(const uint8_t* in, size_t in_size, size_t out_size, const std::string& path) {
  std::vector<uint8_t> out(out_size);
  size_t ip = 0, op = 0;
  auto bad = [&]() -> Error { return Error(path + ": corrupt compressed data"); };
  while (ip < in_size) {
    const unsigned ctrl = in[ip++];
    if (ctrl < 32) {  // literal run of ctrl + 1 bytes
      const size_t n = ctrl + 1;
      if (ip + n > in_size || op + n > out_size) throw bad();
      std::memcpy(&out[op], &in[ip], n);
      ip += n;
      op += n;
    } else {  // back reference
      size_t len = ctrl >> 5;
      if (len == 7) {
        if (ip >= in_size) throw bad();
        len += in[ip++];
      }
      if (ip >= in_size) throw bad();
      const size_t back = ((ctrl & 0x1f) << 8) + in[ip++] + 1;
      len += 2;
      if (back > op || op + len > out_size) throw bad();
      for (size_t k = 0; k < len; ++k, ++op) out[op] = out[op - back];
    }
  }
  if (op != out_size) throw bad();
  return out;
}

double readValue(const uint8_t* p, const Field& f) {
  if (f.type == 'F' && f.size == 4) {
    float v;
    std::memcpy(&v, p, 4);
    return v;
  }
  double v;
  std::memcpy(&v, p, 8);
  return v;
}

}  // namespace

std::vector<Eigen::Vector3d> readPcd(const std::string& path) {
  const std::vector<uint8_t> bytes = core::readFileBytes(path);
  if (bytes.empty()) throw Error(path + ": file is empty");
  std::vector<Field> fields;
  size_t points = 0, pos = 0;
  bool have_points = false;
  std::string data;
  while (data.empty()) {
    const size_t eol = std::find(bytes.begin() + pos, bytes.end(), '\n') - bytes.begin();
    if (eol >= bytes.size()) throw Error(path + ": PCD header has no DATA line");
    std::istringstream line(std::string(bytes.begin() + pos, bytes.begin() + eol));
    pos = eol + 1;
    std::string key;
    if (!(line >> key) || key[0] == '#') continue;
    if (key == "FIELDS") {
      std::string name;
      while (line >> name) fields.push_back({name});
    } else if (key == "SIZE" || key == "TYPE" || key == "COUNT") {
      for (auto& f : fields) {
        std::string v;
        if (!(line >> v)) throw Error(path + ": " + key + " lists fewer entries than FIELDS");
        if (key == "SIZE") f.size = std::atoi(v.c_str());
        if (key == "TYPE") f.type = v[0];
        if (key == "COUNT") f.count = std::atoi(v.c_str());
      }
    } else if (key == "POINTS") {
      long long n = -1;
      line >> n;
      if (n < 0) throw Error(path + ": invalid POINTS");
      points = static_cast<size_t>(n);
      have_points = true;
    } else if (key == "DATA") {
      line >> data;
    }
  }
  if (!have_points) throw Error(path + ": PCD header has no POINTS line");
  if (points == 0) throw Error(path + ": point cloud has no points");
  size_t stride = 0, values = 0;
  int ix = -1, iy = -1, iz = -1;
  for (size_t i = 0; i < fields.size(); ++i) {
    Field& f = fields[i];
    if (f.size <= 0 || f.count <= 0) throw Error(path + ": invalid SIZE or COUNT of field " + f.name);
    f.offset = data == "ascii" ? values : stride;
    stride += static_cast<size_t>(f.size) * f.count;
    values += f.count;
    const int slot = f.name == "x" ? 0 : f.name == "y" ? 1 : f.name == "z" ? 2 : -1;
    if (slot >= 0 && !(f.type == 'F' && (f.size == 4 || f.size == 8)))
      throw Error(path + ": field " + f.name + " must be a float (TYPE F, SIZE 4 or 8)");
    if (slot == 0) ix = static_cast<int>(i);
    if (slot == 1) iy = static_cast<int>(i);
    if (slot == 2) iz = static_cast<int>(i);
  }
  if (ix < 0 || iy < 0 || iz < 0) throw Error(path + ": PCD has no x y z fields");

  std::vector<Eigen::Vector3d> out;
  out.reserve(points);
  auto keep = [&](double x, double y, double z) {
    if (std::isfinite(x) && std::isfinite(y) && std::isfinite(z)) out.emplace_back(x, y, z);
  };
  if (data == "ascii") {
    std::istringstream body(std::string(bytes.begin() + pos, bytes.end()));
    std::vector<double> row(values);
    for (size_t p = 0; p < points; ++p) {
      for (size_t k = 0; k < values; ++k) {
        std::string token;
        if (!(body >> token)) throw Error(path + ": truncated ASCII data (" + std::to_string(p) + " of " +
                                          std::to_string(points) + " points)");
        char* end = nullptr;
        row[k] = std::strtod(token.c_str(), &end);
        if (end == token.c_str()) throw Error(path + ": malformed value '" + token + "' in point " + std::to_string(p));
      }
      keep(row[fields[ix].offset], row[fields[iy].offset], row[fields[iz].offset]);
    }
  } else if (data == "binary") {
    const size_t need = points * stride;
    if (bytes.size() - pos < need)
      throw Error(path + ": truncated binary data (" + std::to_string(bytes.size() - pos) + " of " +
                  std::to_string(need) + " bytes)");
    for (size_t p = 0; p < points; ++p) {
      const uint8_t* base = &bytes[pos + p * stride];
      keep(readValue(base + fields[ix].offset, fields[ix]), readValue(base + fields[iy].offset, fields[iy]),
           readValue(base + fields[iz].offset, fields[iz]));
    }
  } else if (data == "binary_compressed") {
    if (bytes.size() - pos < 8) throw Error(path + ": truncated compressed header");
    uint32_t packed = 0, unpacked = 0;
    std::memcpy(&packed, &bytes[pos], 4);
    std::memcpy(&unpacked, &bytes[pos + 4], 4);
    if (bytes.size() - pos - 8 < packed) throw Error(path + ": truncated compressed data");
    if (unpacked != points * stride) throw Error(path + ": compressed size does not match POINTS and fields");
    const auto raw = lzfDecompress(&bytes[pos + 8], packed, unpacked, path);
    // Decompressed data is stored field by field: each field's values for all points in turn.
    auto column = [&](int i, size_t p) {
      size_t start = 0;
      for (int k = 0; k < i; ++k) start += points * fields[k].size * fields[k].count;
      return readValue(&raw[start + p * fields[i].size * fields[i].count], fields[i]);
    };
    for (size_t p = 0; p < points; ++p) keep(column(ix, p), column(iy, p), column(iz, p));
  } else {
    throw Error(path + ": unknown PCD DATA kind '" + data + "'");
  }
  if (out.empty()) throw Error(path + ": point cloud has no finite points");
  return out;
}

}  // namespace scx::sim::detail
