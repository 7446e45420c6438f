#pragma once
// Block-hashed voxel layers as in voxblox: blocks of kBlockSize^3 plain voxel structs, allocated on
// demand and found through a hash map from block index. All layers of one voxel size share the grid
// of core/voxel_index.h, so a voxel of the measured layer and of the SC layer correspond one to one.
#include <algorithm>
#include <atomic>
#include <cstdint>
#include <memory>
#include <unordered_map>
#include <vector>

#include <Eigen/Core>

#include "scx/core/voxel_index.h"

namespace scx::maps {

constexpr int kBlockSize = 16;
constexpr int kBlockVoxels = kBlockSize * kBlockSize * kBlockSize;

// A new block revision, unique across all layers of the process, so that a block that replaces
// another (a layer loaded or rebuilt) never repeats the revision a reader saw.
inline uint64_t nextBlockRevision() {
  static std::atomic<uint64_t> count{0};
  return count.fetch_add(1, std::memory_order_relaxed) + 1;
}

// A reader's answer for a layer that keeps no block revisions: never equal to one seen before.
constexpr uint64_t kUntrackedRevision = ~uint64_t{0};

template <class Voxel>
class Block {
 public:
  explicit Block(const core::BlockIndex& index) : index_(index), voxels_(new Voxel[kBlockVoxels]()) {}

  const core::BlockIndex& index() const { return index_; }
  core::VoxelIndex firstVoxel() const { return index_ * kBlockSize; }

  static int linear(const Eigen::Vector3i& local) {
    return local.x() + kBlockSize * (local.y() + kBlockSize * local.z());
  }
  static Eigen::Vector3i local(int linear) {
    return {linear % kBlockSize, (linear / kBlockSize) % kBlockSize, linear / (kBlockSize * kBlockSize)};
  }
  Voxel& voxel(int linear) { return voxels_[linear]; }
  const Voxel& voxel(int linear) const { return voxels_[linear]; }
  Voxel& voxelAt(const core::VoxelIndex& global) { return voxels_[linear(global - firstVoxel())]; }
  const Voxel& voxelAt(const core::VoxelIndex& global) const { return voxels_[linear(global - firstVoxel())]; }

  // Re-labels the block and clears every voxel, so that an allocation can be reused.
  void reset(const core::BlockIndex& index) {
    index_ = index;
    updated = false;
    revision = 0;
    std::fill(voxels_.get(), voxels_.get() + kBlockVoxels, Voxel());
  }

  // Set by integrators, cleared by consumers such as the ESDF (voxblox's "updated" flag).
  bool updated = false;
  // A revision taken when the block was allocated or its voxels last changed (Layer::touch): any
  // number of readers compare it with the one they last saw, where `updated` serves one consumer.
  // 0: never stamped. Writers that change voxels through the block touch it.
  uint64_t revision = 0;

  // What an integrator or a fusion does to a block it changed: flags it and stamps its revision.
  void markUpdated(uint64_t new_revision) {
    updated = true;
    revision = new_revision;
  }

 private:
  core::BlockIndex index_;
  std::unique_ptr<Voxel[]> voxels_;
};

template <class Voxel>
class Layer {
 public:
  using BlockType = Block<Voxel>;
  using BlockMap = std::unordered_map<core::BlockIndex, std::unique_ptr<BlockType>, core::IndexHash>;

  explicit Layer(double voxel_size) : voxel_size_(voxel_size) {}

  double voxelSize() const { return voxel_size_; }
  double blockSize() const { return voxel_size_ * kBlockSize; }
  size_t blockCount() const { return blocks_.size(); }
  size_t allocatedVoxels() const { return blocks_.size() * kBlockVoxels; }
  // Heap bytes of the layer: voxel arrays, block objects, hash nodes and buckets.
  size_t memoryBytes() const {
    constexpr size_t node = sizeof(typename BlockMap::value_type) + sizeof(void*) + sizeof(size_t);
    return blocks_.size() * (kBlockVoxels * sizeof(Voxel) + sizeof(BlockType) + node) +
           blocks_.bucket_count() * sizeof(void*);
  }

  BlockType* block(const core::BlockIndex& b) {
    const auto it = blocks_.find(b);
    return it == blocks_.end() ? nullptr : it->second.get();
  }
  const BlockType* block(const core::BlockIndex& b) const {
    const auto it = blocks_.find(b);
    return it == blocks_.end() ? nullptr : it->second.get();
  }
  BlockType& allocateBlock(const core::BlockIndex& b) {
    auto& slot = blocks_[b];
    if (!slot) {
      slot = std::make_unique<BlockType>(b);
      touch(*slot);
    }
    return *slot;
  }
  // Takes a block filled elsewhere (e.g. by an integrator thread); replaces one of the same index.
  BlockType& insertBlock(std::unique_ptr<BlockType> block) {
    auto& slot = blocks_[block->index()];
    slot = std::move(block);
    touch(*slot);
    return *slot;
  }
  // Records that the block's voxels changed. Writers on several threads stamp their blocks with one
  // nextBlockRevision() taken before they start instead.
  static void touch(BlockType& block) { block.revision = nextBlockRevision(); }
  // The block's revision; 0 where it is not allocated.
  uint64_t blockRevision(const core::BlockIndex& b) const {
    const BlockType* found = block(b);
    return found ? found->revision : 0;
  }
  void removeBlock(const core::BlockIndex& b) { blocks_.erase(b); }
  void clear() { blocks_.clear(); }

  // nullptr when the voxel's block is not allocated. The mutable accessors touch the block.
  Voxel* voxel(const core::VoxelIndex& v) {
    BlockType* b = block(core::blockIndex(v, kBlockSize));
    if (!b) return nullptr;
    touch(*b);
    return &b->voxelAt(v);
  }
  const Voxel* voxel(const core::VoxelIndex& v) const {
    const BlockType* b = block(core::blockIndex(v, kBlockSize));
    return b ? &b->voxelAt(v) : nullptr;
  }
  Voxel& allocateVoxel(const core::VoxelIndex& v) {
    BlockType& b = allocateBlock(core::blockIndex(v, kBlockSize));
    touch(b);
    return b.voxelAt(v);
  }
  const Voxel* voxelAt(const Eigen::Vector3d& p) const { return voxel(core::voxelIndex(p, voxel_size_)); }
  // Walks the row of `count` voxels first, first + x, ...: run(voxels, k, n) for each stretch of n
  // voxels from first + k x inside one block, `voxels` its first (nullptr where unallocated); one
  // block look-up per stretch instead of one per voxel.
  template <class Run>
  void visitRow(const core::VoxelIndex& first, int count, Run&& run) const {
    core::VoxelIndex v = first;
    for (int k = 0; k < count;) {
      const core::BlockIndex b = core::blockIndex(v, kBlockSize);
      const int n = std::min(count - k, (b.x() + 1) * kBlockSize - v.x());
      const BlockType* block = this->block(b);
      run(block ? &block->voxelAt(v) : nullptr, k, n);
      k += n;
      v.x() += n;
    }
  }

  BlockMap& blocks() { return blocks_; }
  const BlockMap& blocks() const { return blocks_; }
  // Block indices in a fixed (sorted) order, for deterministic iteration and files.
  std::vector<core::BlockIndex> sortedBlockIndices() const;

 private:
  double voxel_size_;
  BlockMap blocks_;
};

template <class Voxel>
std::vector<core::BlockIndex> Layer<Voxel>::sortedBlockIndices() const {
  std::vector<core::BlockIndex> out;
  out.reserve(blocks_.size());
  for (const auto& kv : blocks_) out.push_back(kv.first);
  std::sort(out.begin(), out.end(), [](const core::BlockIndex& a, const core::BlockIndex& b) {
    if (a.z() != b.z()) return a.z() < b.z();
    if (a.y() != b.y()) return a.y() < b.y();
    return a.x() < b.x();
  });
  return out;
}

}  // namespace scx::maps
