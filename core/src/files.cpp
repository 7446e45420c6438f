#include "scx/core/files.h"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <fcntl.h>
#include <unistd.h>

#include "scx/core/error.h"

namespace scx::core {

void writeFileAtomic(const std::string& path, const void* data, size_t bytes) {
  writeFileAtomic(path, {FilePiece{data, bytes}});
}

namespace {

// The temporary name is unique per host and process: shards on several nodes may write into one
// shared folder.
std::string temporaryName(const std::string& path) {
  char host[256] = {};
  ::gethostname(host, sizeof(host) - 1);
  return path + ".tmp." + host + "." + std::to_string(::getpid());
}

// 0, or the errno of the failed write.
int writeAll(int fd, const void* data, size_t bytes) {
  const char* p = static_cast<const char*>(data);
  while (bytes > 0) {
    const ssize_t n = ::write(fd, p, bytes);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return n < 0 ? errno : EIO;
    p += n;
    bytes -= static_cast<size_t>(n);
  }
  return 0;
}

// After a rename, the directory entry reaches the disk only once the directory is synced.
void syncDirectoryOf(const std::string& path) {
  std::string dir = std::filesystem::path(path).parent_path().string();
  if (dir.empty()) dir = ".";
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;  // the file is in place; only its durability after a power cut is at stake
  ::fsync(fd);
  ::close(fd);
}

}  // namespace

void writeFileAtomic(const std::string& path, std::initializer_list<FilePiece> pieces) {
  const std::string tmp = temporaryName(path);
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw Error(path + ": cannot open for writing: " + std::strerror(errno));
  // The data reaches the disk before the name: a crash never leaves a renamed, empty file.
  int error = 0;
  for (const auto& piece : pieces)
    if (!error) error = writeAll(fd, piece.data, piece.bytes);
  if (!error && ::fsync(fd) != 0) error = errno;
  if (error) {
    ::close(fd);
    std::remove(tmp.c_str());
    throw Error(path + ": write failed: " + std::strerror(error));
  }
  ::close(fd);
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    std::remove(tmp.c_str());
    throw Error(path + ": cannot rename temporary file into place: " + why);
  }
  syncDirectoryOf(path);
}

void writeTextAtomic(const std::string& path, const std::string& text) {
  writeFileAtomic(path, text.data(), text.size());
}

std::vector<uint8_t> readFileBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path + ": cannot open: " + std::strerror(errno));
  std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return bytes;
}

std::string readText(const std::string& path) {
  const auto bytes = readFileBytes(path);
  return std::string(bytes.begin(), bytes.end());
}

void makeDirectories(const std::string& path) {
  std::error_code ec;
  std::filesystem::create_directories(path, ec);
  if (ec) throw Error(path + ": cannot create directory: " + ec.message());
}

std::string fileExtension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  if (!ext.empty() && ext[0] == '.') ext.erase(0, 1);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}

}  // namespace scx::core
