#pragma once
// Where scx finds the files it ships (the network model, scenario and sweep files, worlds) from any
// working directory. Shipped files are named by their repository paths (`learning/models/...`,
// `experiments/worlds/...`) in configs and defaults, and an installation keeps those paths under
// <prefix>/share/scx (CMakeLists.txt installs them so). A relative path that does not exist from the
// working directory is looked up, in order, under <dir of the executable>/../share/scx (an
// installation) and, for programs of the build tree, in the source tree it was built from.
#include <string>

namespace scx::core {

// The first of those candidates that exists; the path unchanged when none does (so that the error
// names the path the user gave) or when it is absolute.
std::string findDataFile(const std::string& path);

}  // namespace scx::core
