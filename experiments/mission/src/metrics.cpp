#include "scx/experiments/metrics.h"

#include <cmath>
#include <limits>

#include "scx/core/error.h"

namespace scx::experiments {
namespace {

// Counts over one subset of V.
struct Counts {
  size_t total = 0, known = 0, correct = 0, measured = 0;
  size_t map_free = 0, map_occupied = 0, true_free_known = 0, true_occupied_known = 0;
  size_t free_hits = 0, occupied_hits = 0;

  void add(bool truly_occupied, const maps::MapAnswer& a, bool sensed) {
    ++total;
    measured += sensed;
    if (a.state == core::VoxelState::Unknown) return;
    ++known;
    const bool map_occ = a.state == core::VoxelState::Occupied;
    map_occupied += map_occ;
    map_free += !map_occ;
    true_occupied_known += truly_occupied;
    true_free_known += !truly_occupied;
    if (map_occ == truly_occupied) {
      ++correct;
      occupied_hits += map_occ;
      free_hits += !map_occ;
    }
  }

  static double ratio(size_t a, size_t b) {
    return b == 0 ? std::numeric_limits<double>::quiet_NaN() : static_cast<double>(a) / static_cast<double>(b);
  }

  MapMetrics metrics(size_t all_observable) const {
    MapMetrics m;
    m.E = ratio(known, all_observable);
    m.C = ratio(correct, all_observable);
    m.M = ratio(measured, all_observable);
    m.P = ratio(correct, known);
    m.P_f = ratio(free_hits, map_free);
    m.P_o = ratio(occupied_hits, map_occupied);
    m.R_f = ratio(free_hits, true_free_known);
    m.R_o = ratio(occupied_hits, true_occupied_known);
    return m;
  }
};

}  // namespace

MetricsSample evaluateMap(const core::GroundTruthGrid& truth, const MapQuery& query, const SensedQuery& sensed,
                          double time) {
  Counts all, unobserved;
  const auto& observable = truth.observableMask();
  const auto& labels = truth.labels();
  for (size_t i = 0; i < truth.size(); ++i) {
    if (!observable[i]) continue;
    const core::VoxelIndex v = truth.voxelAt(i);
    const maps::MapAnswer a = query(v);
    const bool observed = sensed(v);
    all.add(labels[i] != 0, a, observed);
    if (!observed) unobserved.add(labels[i] != 0, a, false);
  }
  MetricsSample s;
  s.time = time;
  s.all = all.metrics(all.total);
  // On the unobserved voxels, E and C are fractions of those voxels.
  s.unobserved = unobserved.metrics(unobserved.total);
  return s;
}

}  // namespace scx::experiments
