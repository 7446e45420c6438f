#include "scx/maps/layer_file.h"

#include <cmath>

namespace scx::maps {

core::BinaryWriter beginMapFile(const MapFileHeader& header) {
  core::BinaryWriter w(kMapFileMagic, kMapFileVersion);
  w.write(header.voxel_size);
  w.write(header.block_size);
  w.writeString(header.voxel_type);
  w.write(header.voxel_bytes);
  return w;
}

core::BinaryReader openMapFile(const std::string& path, MapFileHeader& header) {
  core::BinaryReader r(path, kMapFileMagic, kMapFileVersion);
  header.voxel_size = r.read<double>();
  header.block_size = r.read<int32_t>();
  header.voxel_type = r.readString();
  header.voxel_bytes = r.read<uint32_t>();
  return r;
}

void expectMapFileHeader(const core::BinaryReader& reader, const MapFileHeader& found, const MapFileHeader& expected) {
  if (found.voxel_type != expected.voxel_type)
    reader.fail("voxel type '" + found.voxel_type + "', expected '" + expected.voxel_type + "'");
  if (found.voxel_bytes != expected.voxel_bytes)
    reader.fail("voxels of " + std::to_string(found.voxel_bytes) + " bytes, expected " +
                std::to_string(expected.voxel_bytes));
  if (found.block_size != expected.block_size)
    reader.fail("block size " + std::to_string(found.block_size) + ", expected " + std::to_string(expected.block_size));
  // Voxel sizes come from the same configs, so they agree to the last bit or are different grids.
  if (!(std::abs(found.voxel_size - expected.voxel_size) <= 1e-12 * expected.voxel_size))
    reader.fail("voxel size " + std::to_string(found.voxel_size) + " m, expected " +
                std::to_string(expected.voxel_size) + " m");
}

core::BlockIndex readBlockIndex(core::BinaryReader& reader) {
  core::BlockIndex b;
  for (int i = 0; i < 3; ++i) {
    b[i] = reader.read<int32_t>();
    if (b[i] < -kMaxFileBlockIndex || b[i] > kMaxFileBlockIndex)
      reader.fail("block index " + std::to_string(b[i]) + " beyond +-" + std::to_string(kMaxFileBlockIndex));
  }
  return b;
}

std::string mapFileVoxelType(const std::string& path) {
  MapFileHeader header;
  openMapFile(path, header);
  return header.voxel_type;
}

}  // namespace scx::maps
