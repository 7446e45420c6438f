#include "scx/planners/map_changes.h"

#include <cstring>
#include <type_traits>

namespace scx::planners {
namespace {

// Bit for bit, so that a change between equal values (0 and -0) counts and NaN equals itself; a
// loop the compiler vectorises (rows are short: a library call per row cost more than the compare).
template <class T>
bool sameBits(const T* a, const T* b, int count) {
  using Bits = std::conditional_t<sizeof(T) == 4, uint32_t, uint8_t>;
  static_assert(sizeof(T) == sizeof(Bits));
  Bits differ = 0;
  for (int k = 0; k < count; ++k) {
    Bits x, y;
    std::memcpy(&x, a + k, sizeof(T));
    std::memcpy(&y, b + k, sizeof(T));
    differ |= x ^ y;
  }
  return differ == 0;
}

int floorMod(int a, int b) { return ((a % b) + b) % b; }

}  // namespace

CodeTransitions transitionsBetween(const std::array<uint8_t, kVoxelCodes>& classes) {
  CodeTransitions t{};
  for (size_t a = 0; a < kVoxelCodes; ++a)
    for (size_t b = 0; b < kVoxelCodes; ++b)
      if (classes[a] != classes[b]) t[a] |= static_cast<uint16_t>(1u << b);
  return t;
}

MapChanges::MapChanges(const core::BlockIndex& first_block, const Eigen::Vector3i& block_dims)
    : first_block_(first_block), block_dims_(block_dims) {
  blocks_.assign(static_cast<size_t>(block_dims.prod()), Revisions{});
  cells_.assign(blocks_.size() * kCellsPerBlock, Revisions{});
}

int MapChanges::track(const CodeTransitions& transitions) const {
  for (size_t t = 0; t < tracked_.size(); ++t)
    if (tracked_[t].transitions == transitions) return static_cast<int>(t);
  Tracked& t = tracked_.emplace_back();
  t.transitions = transitions;
  for (const Revisions& r : blocks_) t.blocks.push_back(r.codes);
  for (const Revisions& r : cells_) t.cells.push_back(r.codes);
  return static_cast<int>(tracked_.size()) - 1;
}

bool MapChanges::changedSince(uint64_t since, const Reads& reads, const std::vector<BlockCells>& cells) const {
  for (const BlockCells& b : cells) {
    if (!blockChangedSince(since, reads, b.block)) continue;
    for (size_t w = 0; w < b.cells.size(); ++w)
      for (uint64_t bits = b.cells[w]; bits != 0; bits &= bits - 1) {
        const int cell = static_cast<int>(64 * w) + __builtin_ctzll(bits);
        if (cellChangedSince(since, reads, b.block, cell)) return true;
      }
  }
  return false;
}

std::vector<MapChanges::BlockCells> MapChanges::cellsChangedSince(uint64_t since, const Reads& reads,
                                                                  const std::vector<BlockCells>& cells) const {
  std::vector<BlockCells> changed;
  for (const BlockCells& b : cells) {
    if (!blockChangedSince(since, reads, b.block)) continue;
    BlockCells c{b.block, {}};
    bool any = false;
    for (size_t w = 0; w < b.cells.size(); ++w)
      for (uint64_t bits = b.cells[w]; bits != 0; bits &= bits - 1) {
        const int cell = static_cast<int>(64 * w) + __builtin_ctzll(bits);
        if (!cellChangedSince(since, reads, b.block, cell)) continue;
        c.cells[w] |= uint64_t{1} << (cell % 64);
        any = true;
      }
    if (any) changed.push_back(c);
  }
  return changed;
}

bool MapChanges::changedSince(uint64_t since, const Reads& reads, const core::VoxelIndex& lo,
                              const core::VoxelIndex& hi) const {
  const core::BlockIndex first = core::blockIndex(lo, maps::kBlockSize), last = core::blockIndex(hi, maps::kBlockSize);
  for (int bz = first.z(); bz <= last.z(); ++bz)
    for (int by = first.y(); by <= last.y(); ++by)
      for (int bx = first.x(); bx <= last.x(); ++bx) {
        const core::BlockIndex b(bx, by, bz);
        const size_t block = blockLinear(b);
        if (!blockChangedSince(since, reads, block)) continue;
        // The box's voxels in this block, by cells.
        const core::VoxelIndex from = lo.cwiseMax(b * maps::kBlockSize);
        const core::VoxelIndex to =
            hi.cwiseMin(b * maps::kBlockSize + core::VoxelIndex::Constant(maps::kBlockSize - 1));
        for (int z = from.z(); z <= to.z(); z += kCellSize - floorMod(z, kCellSize))
          for (int y = from.y(); y <= to.y(); y += kCellSize - floorMod(y, kCellSize))
            for (int x = from.x(); x <= to.x(); x += kCellSize - floorMod(x, kCellSize))
              if (cellChangedSince(since, reads, block, cellInBlock({x, y, z}))) return true;
      }
  return false;
}

void MapChanges::compare(const core::VoxelIndex& first, int count, const VoxelCode* codes, const float* probabilities,
                         const float* distances, const VoxelCode* new_codes, const float* new_probabilities,
                         const float* new_distances) {
  const uint64_t stamp = revision_ + 1;
  const size_t block = blockLinear(core::blockIndex(first, maps::kBlockSize));
  for (int k0 = 0; k0 < count;) {
    const core::VoxelIndex at = first + core::VoxelIndex(k0, 0, 0);
    const int n = std::min(count - k0, kCellSize - floorMod(at.x(), kCellSize));
    const size_t cell = block * kCellsPerBlock + static_cast<size_t>(cellInBlock(at));
    Revisions& c = cells_[cell];
    if (!sameBits(probabilities + k0, new_probabilities + k0, n)) c.probabilities = stamp;
    if (!sameBits(distances + k0, new_distances + k0, n)) c.distances = stamp;
    if (!sameBits(codes + k0, new_codes + k0, n)) {
      c.codes = stamp;
      for (Tracked& t : tracked_)
        for (int k = k0; k < k0 + n; ++k)
          if ((t.transitions[codes[k]] >> new_codes[k]) & 1u) {
            t.cells[cell] = t.blocks[block] = stamp;
            break;
          }
    }
    if (c.codes == stamp || c.probabilities == stamp || c.distances == stamp) {
      Revisions& b = blocks_[block];
      b.codes = std::max(b.codes, c.codes);
      b.probabilities = std::max(b.probabilities, c.probabilities);
      b.distances = std::max(b.distances, c.distances);
      pending_ = true;
    }
    k0 += n;
  }
}

}  // namespace scx::planners
