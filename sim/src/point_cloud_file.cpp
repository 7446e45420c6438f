#include "point_cloud_file.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <sstream>

#include "scx/core/error.h"

namespace scx::sim::detail {
namespace {

// Bounds of the header, so that the size of one point cannot overflow: PCL's own files have a few
// fields of at most 8 bytes (and COUNT 1, or 33 for a histogram).
constexpr size_t kMaxFields = 256;
constexpr uint64_t kMaxCount = 65536;

struct Field {
  std::string name;
  int size = 4;
  char type = 'F';
  uint64_t count = 1;
  size_t offset = 0;  // bytes into one point (binary) or value index (ascii)
};

// A non-negative decimal integer, all of `text`; anything else (signs, exponents, garbage) fails.
bool parseCount(const std::string& text, uint64_t& out) {
  if (text.empty() || text.size() > 19 || !std::all_of(text.begin(), text.end(), ::isdigit)) return false;
  out = std::stoull(text);
  return true;
}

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
  if (f.size == 4) {
    float v;
    std::memcpy(&v, p, 4);
    return v;
  }
  double v;
  std::memcpy(&v, p, 8);
  return v;
}

struct Header {
  std::vector<Field> fields;
  uint64_t points = 0, width = 0, height = 1;
  bool have_points = false, have_width = false;
  std::string data;
  size_t body = 0;  // first byte after the DATA line
};

Header parseHeader(const std::vector<uint8_t>& bytes, const std::string& path) {
  Header h;
  size_t pos = 0;
  while (h.data.empty()) {
    const size_t eol = std::find(bytes.begin() + pos, bytes.end(), '\n') - bytes.begin();
    if (eol >= bytes.size()) throw Error(path + ": PCD header has no DATA line");
    std::istringstream line(std::string(bytes.begin() + pos, bytes.begin() + eol));
    pos = eol + 1;
    std::string key;
    if (!(line >> key) || key[0] == '#') continue;
    auto count = [&](const char* what) {
      std::string v;
      uint64_t n = 0;
      if (!(line >> v) || !parseCount(v, n)) throw Error(path + ": invalid " + std::string(what) + " '" + v + "'");
      return n;
    };
    if (key == "FIELDS") {
      std::string name;
      while (line >> name) {
        if (h.fields.size() == kMaxFields) throw Error(path + ": more than " + std::to_string(kMaxFields) + " FIELDS");
        h.fields.push_back({name});
      }
    } else if (key == "SIZE" || key == "TYPE" || key == "COUNT") {
      for (auto& f : h.fields) {
        std::string v;
        if (!(line >> v)) throw Error(path + ": " + key + " lists fewer entries than FIELDS");
        const std::string what = key + " of field " + f.name;
        if (key == "TYPE") {
          if (v != "F" && v != "I" && v != "U") throw Error(path + ": invalid " + what + " '" + v + "'");
          f.type = v[0];
        } else {
          uint64_t n = 0;
          if (!parseCount(v, n)) throw Error(path + ": invalid " + what + " '" + v + "'");
          if (key == "SIZE" && n != 1 && n != 2 && n != 4 && n != 8)
            throw Error(path + ": invalid " + what + " " + v + " (expected 1, 2, 4 or 8)");
          if (key == "COUNT" && (n == 0 || n > kMaxCount))
            throw Error(path + ": invalid " + what + " " + v + " (expected 1.." + std::to_string(kMaxCount) + ")");
          if (key == "SIZE") f.size = static_cast<int>(n);
          if (key == "COUNT") f.count = n;
        }
      }
    } else if (key == "POINTS") {
      h.points = count("POINTS");
      h.have_points = true;
    } else if (key == "WIDTH") {
      h.width = count("WIDTH");
      h.have_width = true;
    } else if (key == "HEIGHT") {
      h.height = count("HEIGHT");
    } else if (key == "DATA") {
      if (!(line >> h.data)) throw Error(path + ": DATA line names no kind");
    }
  }
  h.body = pos;
  return h;
}

}  // namespace

std::vector<Eigen::Vector3d> parsePcd(const std::vector<uint8_t>& bytes, const std::string& path,
                                      const WorldLimits& limits) {
  if (bytes.empty()) throw Error(path + ": file is empty");
  Header h = parseHeader(bytes, path);
  if (!h.have_points) throw Error(path + ": PCD header has no POINTS line");
  if (h.points == 0) throw Error(path + ": point cloud has no points");
  requireWithinLimit(h.points, limits.max_points, "max_points", path, "points");
  // PCL's readers require WIDTH x HEIGHT = POINTS; a mismatch means a damaged header.
  uint64_t cells = 0;
  if (h.have_width && (__builtin_mul_overflow(h.width, h.height, &cells) || cells != h.points))
    throw Error(path + ": WIDTH x HEIGHT = " + std::to_string(h.width) + " x " + std::to_string(h.height) +
                " differs from POINTS " + std::to_string(h.points));
  const size_t points = h.points;
  std::vector<Field>& fields = h.fields;
  size_t stride = 0, values = 0;  // cannot overflow: at most kMaxFields x kMaxCount x 8
  int ix = -1, iy = -1, iz = -1;
  for (size_t i = 0; i < fields.size(); ++i) {
    Field& f = fields[i];
    f.offset = h.data == "ascii" ? values : stride;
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

  const size_t body_bytes = bytes.size() - h.body;
  std::vector<Eigen::Vector3d> out;
  auto keep = [&](double x, double y, double z) {
    if (std::isfinite(x) && std::isfinite(y) && std::isfinite(z)) out.emplace_back(x, y, z);
  };
  auto trailing = [&](size_t extra) {
    return Error(path + ": " + std::to_string(extra) + " bytes of data beyond its " + std::to_string(points) +
                 " POINTS");
  };
  if (h.data == "ascii") {
    // Each value takes at least two bytes (a digit and a separator): no reservation beyond the data.
    out.reserve(std::min(points, body_bytes / (2 * values) + 1));
    std::istringstream body(std::string(bytes.begin() + h.body, bytes.end()));
    std::vector<double> row(values);
    // As the header types them: a float32 field holds the float nearest to its decimal.
    std::vector<bool> float32(values, false);
    for (const Field& f : fields)
      for (uint64_t c = 0; c < f.count; ++c) float32[f.offset + c] = f.type == 'F' && f.size == 4;
    for (size_t p = 0; p < points; ++p) {
      for (size_t k = 0; k < values; ++k) {
        std::string token;
        if (!(body >> token))
          throw Error(path + ": truncated ASCII data (" + std::to_string(p) + " of " + std::to_string(points) +
                      " points)");
        char* end = nullptr;
        row[k] = float32[k] ? std::strtof(token.c_str(), &end) : std::strtod(token.c_str(), &end);
        if (end == token.c_str() || *end != '\0')
          throw Error(path + ": malformed value '" + token.substr(0, 32) + "' in point " + std::to_string(p));
      }
      keep(row[fields[ix].offset], row[fields[iy].offset], row[fields[iz].offset]);
    }
    std::string extra;
    if (body >> extra) throw Error(path + ": data beyond its " + std::to_string(points) + " POINTS");
  } else if (h.data == "binary") {
    size_t need = 0;
    if (__builtin_mul_overflow(points, stride, &need) || body_bytes < need)
      throw Error(path + ": truncated binary data (" + std::to_string(body_bytes) + " bytes for " +
                  std::to_string(points) + " points of " + std::to_string(stride) + " bytes)");
    if (body_bytes > need) throw trailing(body_bytes - need);
    out.reserve(points);
    for (size_t p = 0; p < points; ++p) {
      const uint8_t* base = &bytes[h.body + p * stride];
      keep(readValue(base + fields[ix].offset, fields[ix]), readValue(base + fields[iy].offset, fields[iy]),
           readValue(base + fields[iz].offset, fields[iz]));
    }
  } else if (h.data == "binary_compressed") {
    if (body_bytes < 8) throw Error(path + ": truncated compressed header");
    uint32_t packed = 0, unpacked = 0;
    std::memcpy(&packed, &bytes[h.body], 4);
    std::memcpy(&unpacked, &bytes[h.body + 4], 4);
    if (body_bytes - 8 < packed) throw Error(path + ": truncated compressed data");
    if (body_bytes - 8 > packed) throw trailing(body_bytes - 8 - packed);
    if (unpacked % stride != 0 || unpacked / stride != points)
      throw Error(path + ": compressed size does not match POINTS and fields");
    requireWithinLimit(unpacked, limits.max_file_bytes, "max_file_bytes", path, "bytes of decompressed data");
    const auto raw = lzfDecompress(&bytes[h.body + 8], packed, unpacked, path);
    // Decompressed data is stored field by field: each field's values for all points in turn.
    auto column = [&](int i, size_t p) {
      size_t start = 0;
      for (int k = 0; k < i; ++k) start += points * fields[k].size * fields[k].count;
      return readValue(&raw[start + p * fields[i].size * fields[i].count], fields[i]);
    };
    out.reserve(points);
    for (size_t p = 0; p < points; ++p) keep(column(ix, p), column(iy, p), column(iz, p));
  } else {
    throw Error(path + ": unknown PCD DATA kind '" + h.data.substr(0, 32) + "'");
  }
  if (out.empty()) throw Error(path + ": point cloud has no finite points");
  return out;
}

}  // namespace scx::sim::detail
