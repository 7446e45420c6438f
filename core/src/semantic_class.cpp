#include "scx/core/semantic_class.h"

#include "scx/core/error.h"

namespace scx::core {
namespace {

const std::array<std::string, kNumClasses> kNames = {"empty", "ceiling", "floor", "wall", "window",    "chair",
                                                     "bed",   "sofa",    "table", "tvs",  "furniture", "objects"};

// The SSCNet / NYU palette.
const std::array<std::array<uint8_t, 3>, kNumClasses> kColors = {{{22, 191, 206},
                                                                  {214, 38, 40},
                                                                  {43, 160, 4},
                                                                  {158, 216, 229},
                                                                  {114, 158, 206},
                                                                  {204, 204, 91},
                                                                  {255, 186, 119},
                                                                  {147, 102, 188},
                                                                  {30, 119, 181},
                                                                  {188, 188, 33},
                                                                  {255, 127, 12},
                                                                  {196, 175, 214}}};

}  // namespace

const std::string& className(int label) {
  static const std::string ignore = "ignore";
  return (label >= 0 && label < kNumClasses) ? kNames[label] : ignore;
}

SemanticClass classFromName(const std::string& name, const std::string& context) {
  for (int c = 0; c < kNumClasses; ++c)
    if (kNames[c] == name) return static_cast<SemanticClass>(c);
  std::string allowed;
  for (const auto& n : kNames) allowed += (allowed.empty() ? "" : ", ") + n;
  throw Error(context + ": unknown class '" + name + "'; expected one of " + allowed);
}

std::array<uint8_t, 3> classColor(int label) {
  return (label >= 0 && label < kNumClasses) ? kColors[label] : std::array<uint8_t, 3>{0, 0, 0};
}

}  // namespace scx::core
