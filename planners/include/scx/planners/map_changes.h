#pragma once
// Where and when the planning map's answers changed, for readers that cache what they computed from
// it (the NBV tree's gains and segment checks) and ask whether what they read has changed since.
//
// The content revision grows by one at each refresh (or hand edit) that changes some voxel's code,
// probability or distance; a refresh that rewrites the answers a voxel held changes nothing, so a
// layer block's revision moving (a TSDF weight, an SC log-odds that keeps its state) does not count.
// Per cell of kCellSize^3 voxels (cells nest in the layers' 16^3 blocks) and per block it keeps the
// revision at which its probabilities and distances last changed, and, for each set of code
// transitions a reader tracks, at which one of its voxels last changed by one of them: to the `sc`
// gain, unknown space becoming measured free changes nothing (both are worth 0 and block no ray).
// Cells are finer than blocks so that what a reader reads (a wall's measured surface, where rays
// stop) and what it does not (the wall's predicted inside) fall apart more often; blocks answer
// first, so that a reader's unchanged blocks cost one look-up each.
#include <algorithm>
#include <array>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "scx/core/voxel_index.h"
#include "scx/maps/layer.h"

namespace scx::planners {

// A voxel's answer packed in one byte: state in bits 0-1, source in bits 2-3 (16 codes, so that
// gains, ray casting and collision modes are lookup tables over codes).
using VoxelCode = uint8_t;
constexpr int kVoxelCodes = 16;

// A set of code transitions: bit b of entry a stands for a voxel's change from code a to code b.
// The transitions outside the set must chain (a -> b and b -> c outside make a -> c outside, as the
// changes within classes do), so that a voxel changed in several steps counts where its change from
// then to now is in the set.
using CodeTransitions = std::array<uint16_t, kVoxelCodes>;
// The transitions between codes of different classes.
CodeTransitions transitionsBetween(const std::array<uint8_t, kVoxelCodes>& classes);

class MapChanges {
 public:
  static constexpr int kCellSize = 2;  // [voxels], a power of 2 (cells are found by bit masks)
  static_assert((kCellSize & (kCellSize - 1)) == 0 && (maps::kBlockSize & (maps::kBlockSize - 1)) == 0 &&
                maps::kBlockSize % kCellSize == 0);
  static constexpr int kCellsPerSide = maps::kBlockSize / kCellSize;
  static constexpr int kCellsPerBlock = kCellsPerSide * kCellsPerSide * kCellsPerSide;
  // A set of the cells of one block, bit c for cell c (cellInBlock).
  using CellMask = std::array<uint64_t, (kCellsPerBlock + 63) / 64>;
  // Cells a reader read, grouped by block (blockLinear).
  struct BlockCells {
    uint32_t block = 0;
    CellMask cells{};
  };
  // What a reader's result depends on: the code changes of a tracked set (a handle from track()),
  // and the probabilities and distances where it reads them.
  struct Reads {
    int transitions = 0;
    bool probabilities = false;
    bool distances = false;
  };

  MapChanges() = default;
  // Changes of the voxels in the blocks [first_block, first_block + block_dims).
  MapChanges(const core::BlockIndex& first_block, const Eigen::Vector3i& block_dims);

  uint64_t revision() const { return revision_; }
  // Starts keeping the revisions of the code changes in `transitions` (a set tracked already is
  // shared) and returns its handle; where codes changed before, that counts as such a change then.
  // Tracking changes no answer, so that readers holding the map const register too.
  int track(const CodeTransitions& transitions) const;

  size_t blockCount() const { return blocks_.size(); }
  size_t blockLinear(const core::BlockIndex& b) const {
    const core::BlockIndex l = b - first_block_;
    return static_cast<size_t>(l.x()) +
           static_cast<size_t>(block_dims_.x()) *
               (static_cast<size_t>(l.y()) + static_cast<size_t>(block_dims_.y()) * static_cast<size_t>(l.z()));
  }
  core::BlockIndex blockAt(size_t linear) const {
    const int i = static_cast<int>(linear);
    return first_block_ + core::BlockIndex(i % block_dims_.x(), (i / block_dims_.x()) % block_dims_.y(),
                                           i / (block_dims_.x() * block_dims_.y()));
  }
  // The cell of a voxel within its block, (x + side (y + side z)) of its coordinates in the block / kCellSize.
  static int cellInBlock(const core::VoxelIndex& v) {
    const core::VoxelIndex l = v - core::blockIndex(v, maps::kBlockSize) * maps::kBlockSize;
    return l.x() / kCellSize + kCellsPerSide * (l.y() / kCellSize + kCellsPerSide * (l.z() / kCellSize));
  }
  // The first voxel of a cell of a block.
  core::VoxelIndex cellFirstVoxel(size_t block, int cell) const {
    return blockAt(block) * maps::kBlockSize + kCellSize * core::VoxelIndex(cell % kCellsPerSide,
                                                                            (cell / kCellsPerSide) % kCellsPerSide,
                                                                            cell / (kCellsPerSide * kCellsPerSide));
  }

  // Whether what `reads` names changed after revision `since` for some voxel of the cells.
  bool changedSince(uint64_t since, const Reads& reads, const std::vector<BlockCells>& cells) const;
  // Those of the cells where it did.
  std::vector<BlockCells> cellsChangedSince(uint64_t since, const Reads& reads,
                                            const std::vector<BlockCells>& cells) const;
  // The same for the voxels of the box [lo, hi] (within the blocks), by the cells they lie in.
  bool changedSince(uint64_t since, const Reads& reads, const core::VoxelIndex& lo, const core::VoxelIndex& hi) const;

  // The writer's side: compares the `count` answers of a row of voxels from `first` (within one
  // block) with the new ones and stamps the cells where they differ with the next revision, which
  // commit() then makes the current one where some did.
  void compare(const core::VoxelIndex& first, int count, const VoxelCode* codes, const float* probabilities,
               const float* distances, const VoxelCode* new_codes, const float* new_probabilities,
               const float* new_distances);
  void commit() {
    if (pending_) ++revision_;
    pending_ = false;
  }

 private:
  // The revisions at which the codes, probabilities and distances of a cell (or of a block's cells)
  // last changed.
  struct Revisions {
    uint64_t codes = 0, probabilities = 0, distances = 0;
  };
  struct Tracked {
    CodeTransitions transitions;
    std::vector<uint64_t> blocks, cells;  // revisions, as blocks_ and cells_
  };
  // The latest revision of what `reads` names, given the tracked set's for the codes.
  static uint64_t latest(uint64_t codes, const Revisions& r, const Reads& reads) {
    uint64_t latest = codes;
    if (reads.probabilities) latest = std::max(latest, r.probabilities);
    if (reads.distances) latest = std::max(latest, r.distances);
    return latest;
  }
  bool blockChangedSince(uint64_t since, const Reads& reads, size_t block) const {
    return latest(tracked_[static_cast<size_t>(reads.transitions)].blocks[block], blocks_[block], reads) > since;
  }
  bool cellChangedSince(uint64_t since, const Reads& reads, size_t block, int cell) const {
    const size_t i = block * kCellsPerBlock + static_cast<size_t>(cell);
    return latest(tracked_[static_cast<size_t>(reads.transitions)].cells[i], cells_[i], reads) > since;
  }

  core::BlockIndex first_block_ = core::BlockIndex::Zero();
  Eigen::Vector3i block_dims_ = Eigen::Vector3i::Zero();
  uint64_t revision_ = 0;
  bool pending_ = false;           // some cell stamped with revision_ + 1
  std::vector<Revisions> blocks_;  // per block (blockLinear): the latest of its cells'
  std::vector<Revisions> cells_;   // per block, then per cell in the block
  mutable std::vector<Tracked> tracked_;
};

}  // namespace scx::planners
