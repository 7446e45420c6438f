#pragma once
// Looking up an entry of a registration table by name. A table is a constant array (or vector) of
// entries, each with a `name`; every extension point (layers, integrators, fusions, map views,
// predictors, gains, planners, trajectory back-ends) keeps one and finds its entries here, so that an
// unknown name gets one message everywhere: "<path>: unknown value 'x'; expected one of a, b".
#include <string>
#include <vector>

#include "scx/core/config.h"

namespace scx::core {

// The names of a table's entries, in table order.
template <class Table>
std::vector<std::string> entryNames(const Table& table) {
  std::vector<std::string> names;
  for (const auto& entry : table) names.emplace_back(entry.name);
  return names;
}

// The entry called `name`; scx::Error naming `path` and the names there are when none is.
template <class Table>
const auto& findEntry(const Table& table, const std::string& name, const std::string& path) {
  for (const auto& entry : table)
    if (name == entry.name) return entry;
  requireChoice(name, entryNames(table), path);
  throw Error(path + ": unknown value '" + name + "'");  // unreachable: requireChoice threw
}

}  // namespace scx::core
