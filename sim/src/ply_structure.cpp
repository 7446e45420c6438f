#include "ply_structure.h"

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <sstream>

#include "scx/core/error.h"

namespace scx::sim::detail {
namespace {

// A polygon with more corners than this is not a face of any mesh scx imports.
constexpr uint64_t kMaxListLength = 1u << 16;

struct Property {
  int size = 0;        // bytes of a scalar, or of a list's items
  int count_size = 0;  // bytes of a list's length; 0 for a scalar
  bool integer = false;
};

struct Element {
  std::string name;
  uint64_t count = 0;
  std::vector<Property> properties;
};

int typeSize(const std::string& type) {
  static const std::pair<const char*, int> kTypes[] = {{"char", 1},  {"uchar", 1},   {"int8", 1},   {"uint8", 1},
                                                       {"short", 2}, {"ushort", 2},  {"int16", 2},  {"uint16", 2},
                                                       {"int", 4},   {"uint", 4},    {"int32", 4},  {"uint32", 4},
                                                       {"float", 4}, {"float32", 4}, {"double", 8}, {"float64", 8}};
  for (const auto& [name, size] : kTypes)
    if (type == name) return size;
  return 0;
}

bool isIntegerType(const std::string& type) {
  return type != "float" && type != "float32" && type != "double" && type != "float64";
}

bool parseCount(const std::string& text, uint64_t& out) {
  if (text.empty() || text.size() > 19 || !std::all_of(text.begin(), text.end(), ::isdigit)) return false;
  out = std::stoull(text);
  return true;
}

class Checker {
 public:
  Checker(const std::vector<uint8_t>& bytes, const std::string& path) : bytes_(bytes), path_(path) {}

  [[noreturn]] void fail(const std::string& problem) const { throw Error(path_ + ": " + problem); }

  // The header's lines; `pos_` ends after end_header.
  std::vector<std::string> headerLines() {
    std::vector<std::string> lines;
    while (true) {
      const size_t eol = std::find(bytes_.begin() + pos_, bytes_.end(), '\n') - bytes_.begin();
      if (eol >= bytes_.size()) fail("PLY header has no end_header line");
      std::string line(bytes_.begin() + pos_, bytes_.begin() + eol);
      if (!line.empty() && line.back() == '\r') line.pop_back();
      pos_ = eol + 1;
      if (line == "end_header") return lines;
      lines.push_back(line);
    }
  }

  void binaryBody(const std::vector<Element>& elements, bool big_endian) {
    for (const Element& e : elements) {
      if (e.properties.empty()) continue;
      for (uint64_t i = 0; i < e.count; ++i)
        for (const Property& p : e.properties) {
          uint64_t n = 1;
          if (p.count_size > 0) n = listLength(readBinaryCount(p.count_size, big_endian, e.name), e, i);
          skip(n * p.size, e, i);
        }
    }
    if (pos_ != bytes_.size()) fail(std::to_string(bytes_.size() - pos_) + " bytes after the declared elements");
  }

  // One element per line, as assimp reads them: a value on the next line, an empty line or a value
  // too many would shift every element after it.
  void asciiBody(const std::vector<Element>& elements) {
    for (const Element& e : elements) {
      for (uint64_t i = 0; i < e.count; ++i) {
        for (const Property& p : e.properties) {
          if (p.count_size > 0) {
            uint64_t n = 0;
            const std::string t = token(e, i);
            if (!parseCount(t, n))
              fail("invalid list length '" + t.substr(0, 32) + "' in " + e.name + " " + std::to_string(i));
            listLength(n, e, i);
            for (uint64_t k = 0; k < n; ++k) number(token(e, i), true, e, i);
          } else {
            number(token(e, i), p.integer, e, i);
          }
        }
        skipBlanks();
        if (pos_ < bytes_.size() && bytes_[pos_] != '\n')
          fail("more values than declared in " + e.name + " " + std::to_string(i));
        ++pos_;
      }
    }
    while (pos_ < bytes_.size() && std::isspace(bytes_[pos_])) ++pos_;
    if (pos_ != bytes_.size()) fail("data after the declared elements");
  }

 private:
  void skip(uint64_t n, const Element& e, uint64_t i) {
    if (n > bytes_.size() - pos_)
      fail("truncated: " + e.name + " " + std::to_string(i) + " of " + std::to_string(e.count));
    pos_ += n;
  }

  uint64_t readBinaryCount(int size, bool big_endian, const std::string& element) {
    if (static_cast<size_t>(size) > bytes_.size() - pos_) fail("truncated in a list of " + element);
    uint8_t b[4] = {0, 0, 0, 0};
    std::memcpy(b, &bytes_[pos_], size);
    if (big_endian) std::reverse(b, b + size);
    pos_ += size;
    uint32_t n = 0;
    std::memcpy(&n, b, 4);
    if (size == 2) n &= 0xffff;
    if (size == 1) n &= 0xff;
    return n;
  }

  // A list's length `n` in element `i` of `e`, refused when no mesh has such a list: a face without
  // corners reached an ai_assert (an abort) in assimp 5.2.5's triangulation.
  uint64_t listLength(uint64_t n, const Element& e, uint64_t i) const {
    if (n > kMaxListLength) fail("list of " + std::to_string(n) + " items in " + e.name + " " + std::to_string(i));
    if (n == 0 && e.name == "face") fail("face " + std::to_string(i) + " has no vertex indices");
    return n;
  }

  // Spaces within a line.
  void skipBlanks() {
    while (pos_ < bytes_.size() && bytes_[pos_] != '\n' && std::isspace(bytes_[pos_])) ++pos_;
  }

  // The next value on the current line of element `i` of `e`.
  std::string token(const Element& e, uint64_t i) {
    skipBlanks();
    const size_t start = pos_;
    while (pos_ < bytes_.size() && !std::isspace(bytes_[pos_])) ++pos_;
    if (start == pos_) fail("truncated: " + e.name + " " + std::to_string(i) + " of " + std::to_string(e.count));
    return std::string(bytes_.begin() + start, bytes_.begin() + pos_);
  }

  void number(const std::string& t, bool integer, const Element& e, uint64_t i) const {
    char* end = nullptr;
    if (integer)
      std::strtoll(t.c_str(), &end, 10);
    else
      std::strtod(t.c_str(), &end);
    if (end == t.c_str() || end != t.c_str() + t.size())  // a NUL inside the value ends strtod early
      fail("malformed value '" + t.substr(0, 32) + "' in " + e.name + " " + std::to_string(i));
  }

  const std::vector<uint8_t>& bytes_;
  const std::string& path_;
  size_t pos_ = 0;
};

}  // namespace

void checkPlyStructure(const std::vector<uint8_t>& bytes, const std::string& path, const WorldLimits& limits) {
  Checker c(bytes, path);
  const std::vector<std::string> lines = c.headerLines();
  if (lines.empty() || lines[0] != "ply") c.fail("not a PLY file (no 'ply' line)");
  std::string format;
  std::vector<Element> elements;
  for (size_t l = 1; l < lines.size(); ++l) {
    std::istringstream in(lines[l]);
    std::string key;
    in >> key;
    if (key.empty() || key == "comment" || key == "obj_info") continue;
    if (key == "format") {
      in >> format;
      if (format != "ascii" && format != "binary_little_endian" && format != "binary_big_endian")
        c.fail("unknown PLY format '" + format.substr(0, 32) + "'");
    } else if (key == "element") {
      Element e;
      std::string n;
      if (!(in >> e.name >> n) || !parseCount(n, e.count))
        c.fail("invalid element line '" + lines[l].substr(0, 64) + "'");
      const bool vertex = e.name == "vertex";
      requireWithinLimit(e.count, vertex ? limits.max_points : limits.max_faces, vertex ? "max_points" : "max_faces",
                         path, e.name + " elements");
      elements.push_back(e);
    } else if (key == "property") {
      if (elements.empty()) c.fail("property before any element");
      std::string type, count_type, item_type;
      Property p;
      in >> type;
      if (type == "list") {
        in >> count_type >> item_type;
        p.count_size = typeSize(count_type);
        p.size = typeSize(item_type);
        if (p.count_size == 0 || p.count_size == 8 || !isIntegerType(count_type) || p.size == 0)
          c.fail("invalid list property '" + lines[l].substr(0, 64) + "'");
        p.integer = isIntegerType(item_type);
      } else {
        p.size = typeSize(type);
        if (p.size == 0) c.fail("unknown property type '" + type.substr(0, 32) + "'");
        p.integer = isIntegerType(type);
      }
      elements.back().properties.push_back(p);
    } else {
      c.fail("unknown header line '" + lines[l].substr(0, 64) + "'");
    }
  }
  if (format.empty()) c.fail("PLY header has no format line");
  if (format == "ascii")
    c.asciiBody(elements);
  else
    c.binaryBody(elements, format == "binary_big_endian");
}

}  // namespace scx::sim::detail
