#include "scx/core/data_files.h"

#include <filesystem>
#include <system_error>

namespace scx::core {
namespace fs = std::filesystem;

std::string findDataFile(const std::string& path) {
  std::error_code ec;
  if (path.empty() || fs::path(path).is_absolute() || fs::exists(path, ec)) return path;
  const fs::path exe_dir = fs::read_symlink("/proc/self/exe", ec).parent_path();
  if (ec) return path;
  const fs::path candidates[] = {
      exe_dir / ".." / "share" / "scx" / path,
      // Only a program of this build tree (bin/ of the build) reads its own source tree.
      fs::equivalent(exe_dir, SCX_BUILD_RUNTIME_DIR, ec) ? fs::path(SCX_BUILD_SOURCE_DIR) / path : fs::path(),
  };
  for (const fs::path& c : candidates)
    if (!c.empty() && fs::exists(c, ec)) return c.lexically_normal().string();
  return path;
}

}  // namespace scx::core
