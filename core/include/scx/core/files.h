#pragma once
// File helpers: nothing written is lost, because every file goes to a temporary name first and is
// renamed into place (a crash leaves either the old file or the new one); the data is fsynced
// before the rename and the directory after it, so a renamed file is complete on disk.
#include <cstdint>
#include <initializer_list>
#include <string>
#include <vector>

namespace scx::core {

void writeFileAtomic(const std::string& path, const void* data, size_t bytes);
// Several pieces written one after the other into one file.
struct FilePiece {
  const void* data;
  size_t bytes;
};
void writeFileAtomic(const std::string& path, std::initializer_list<FilePiece> pieces);
void writeTextAtomic(const std::string& path, const std::string& text);
std::vector<uint8_t> readFileBytes(const std::string& path);  // throws scx::Error naming the file
std::string readText(const std::string& path);
// Creates the directory and its parents; throws scx::Error when it cannot.
void makeDirectories(const std::string& path);
std::string fileExtension(const std::string& path);  // lower case, without the dot

}  // namespace scx::core
