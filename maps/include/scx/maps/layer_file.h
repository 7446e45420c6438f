#pragma once
// Map files of any layer. Layout (core/binary_io.h: little-endian, trailing CRC-32, written to a
// temporary file and renamed):
//   magic "SCXMAPLY" | version | voxel size (double) | block size (int32) | voxel type (string) |
//   voxel bytes (uint32) | payload | crc32
// The payload of a block-hashed layer is the block count and, per block in sorted order, its index
// and its raw voxels. A truncated, corrupted, foreign or mismatched file is refused by scx::Error
// naming the file and the problem.
#include <cstdint>
#include <string>
#include <type_traits>

#include "scx/core/binary_io.h"
#include "scx/maps/layer.h"

namespace scx::maps {

inline constexpr const char* kMapFileMagic = "SCXMAPLY";
inline constexpr uint32_t kMapFileVersion = 1;
// A block index further from the origin is refused: voxel indices (16 per block) and the ESDF's
// distances between them must stay far inside int32 (2^20 blocks of 0.08 m are 1342 km).
inline constexpr int32_t kMaxFileBlockIndex = 1 << 20;

struct MapFileHeader {
  double voxel_size = 0.0;
  int32_t block_size = 0;  // kBlockSize for block-hashed layers, 0 for an octree
  std::string voxel_type;
  uint32_t voxel_bytes = 0;
};

core::BinaryWriter beginMapFile(const MapFileHeader& header);
// Opens a map file (magic, version and checksum verified) and reads its header.
core::BinaryReader openMapFile(const std::string& path, MapFileHeader& header);
// Refuses a header that differs from the expected one, naming the field.
void expectMapFileHeader(const core::BinaryReader& reader, const MapFileHeader& found, const MapFileHeader& expected);
// Reads a block index, refusing one beyond kMaxFileBlockIndex.
core::BlockIndex readBlockIndex(core::BinaryReader& reader);
// The voxel type named in a map file, e.g. to choose the layer kind that reads it.
std::string mapFileVoxelType(const std::string& path);

template <class Voxel>
void writeLayerFile(const Layer<Voxel>& layer, const std::string& path, const std::string& voxel_type) {
  static_assert(std::is_trivially_copyable_v<Voxel>);
  core::BinaryWriter w = beginMapFile({layer.voxelSize(), kBlockSize, voxel_type, sizeof(Voxel)});
  const auto indices = layer.sortedBlockIndices();
  w.write<uint64_t>(indices.size());
  for (const core::BlockIndex& b : indices) {
    w.write<int32_t>(b.x());
    w.write<int32_t>(b.y());
    w.write<int32_t>(b.z());
    w.append(&layer.block(b)->voxel(0), sizeof(Voxel) * kBlockVoxels);
  }
  w.save(path);
}

template <class Voxel>
Layer<Voxel> readLayerFile(const std::string& path, const std::string& voxel_type, double voxel_size) {
  static_assert(std::is_trivially_copyable_v<Voxel>);
  MapFileHeader header;
  core::BinaryReader r = openMapFile(path, header);
  expectMapFileHeader(r, header, {voxel_size, kBlockSize, voxel_type, sizeof(Voxel)});
  Layer<Voxel> layer(voxel_size);
  const auto count = r.read<uint64_t>();
  constexpr size_t kBlockBytes = 3 * sizeof(int32_t) + sizeof(Voxel) * kBlockVoxels;
  if (count > r.remaining() / kBlockBytes) r.fail("block count exceeds the file (truncated)");
  for (uint64_t i = 0; i < count; ++i) {
    const core::BlockIndex b = readBlockIndex(r);
    if (layer.block(b)) r.fail("block listed twice");
    r.extract(&layer.allocateBlock(b).voxel(0), sizeof(Voxel) * kBlockVoxels);
  }
  r.expectEnd();
  return layer;
}

}  // namespace scx::maps
