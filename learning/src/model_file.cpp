#include "model_file.h"

#include <cmath>

#include "scx/core/binary_io.h"
#include "scx/core/config.h"
#include "scx/core/error.h"

namespace scx::learning {
namespace {

constexpr char kModelMagic[] = "SCXSCNET";
constexpr uint32_t kModelVersion = 1;

}  // namespace

void NetworkConfig::check(const std::string& path) const {
  core::require(trunk_channels % 2 == 0, path + ".trunk_channels", "must be even");
  core::require(!dilations.empty() && dilations.size() <= 16, path + ".dilations", "needs 1..16 blocks");
  for (int d : dilations) core::require(d >= 1 && d <= 8, path + ".dilations", "every dilation must be in 1..8");
}

bool NetworkConfig::operator==(const NetworkConfig& o) const {
  return depth_channels == o.depth_channels && trunk_channels == o.trunk_channels && dilations == o.dilations &&
         view_channels == o.view_channels && seed == o.seed;
}

void writeModelFile(const ModelFile& m, const std::string& path) {
  core::BinaryWriter out(kModelMagic, kModelVersion);
  const NetworkConfig& c = m.config;
  out.write<int32_t>(c.depth_channels);
  out.write<int32_t>(c.trunk_channels);
  out.writeVector(std::vector<int32_t>(c.dilations.begin(), c.dilations.end()));
  out.write<uint8_t>(c.view_channels);
  out.write<uint64_t>(c.seed);
  const auto& k = m.conventions.intrinsics;
  out.write<int32_t>(k.width);
  out.write<int32_t>(k.height);
  for (double v : {k.fx, k.fy, k.cx, k.cy, k.max_range}) out.write(v);
  const auto& vol = m.conventions.volume;
  for (int i = 0; i < 3; ++i) out.write<int32_t>(vol.dims[i]);
  for (double v : {vol.voxel_size, vol.ahead, vol.z_min, m.conventions.depth_scale}) out.write(v);
  out.write<uint8_t>(m.calibrated);
  for (double p : m.class_confidence) out.write(p);
  out.write(m.empty_logit_bias);
  out.writeString(m.training_note);
  out.writeVector(m.parameters);
  out.save(path);
}

ModelFile readModelFile(const std::string& path) {
  core::BinaryReader in(path, kModelMagic, kModelVersion);
  ModelFile m;
  NetworkConfig& c = m.config;
  c.depth_channels = in.read<int32_t>();
  c.trunk_channels = in.read<int32_t>();
  const auto dilations = in.readVector<int32_t>(16);
  c.dilations.assign(dilations.begin(), dilations.end());
  c.view_channels = in.read<uint8_t>() != 0;
  c.seed = in.read<uint64_t>();
  auto& k = m.conventions.intrinsics;
  k.width = in.read<int32_t>();
  k.height = in.read<int32_t>();
  for (double* v : {&k.fx, &k.fy, &k.cx, &k.cy, &k.max_range}) *v = in.read<double>();
  auto& vol = m.conventions.volume;
  for (int i = 0; i < 3; ++i) vol.dims[i] = in.read<int32_t>();
  for (double* v : {&vol.voxel_size, &vol.ahead, &vol.z_min, &m.conventions.depth_scale}) *v = in.read<double>();
  m.calibrated = in.read<uint8_t>() != 0;
  for (double& p : m.class_confidence) {
    p = in.read<double>();
    if (!(p >= 0.0 && p <= 1.0)) in.fail("a class confidence outside [0, 1]");
  }
  m.empty_logit_bias = in.read<double>();
  if (!std::isfinite(m.empty_logit_bias)) in.fail("empty-logit bias is not finite");
  m.training_note = in.readString();
  m.parameters = in.readVector<uint8_t>();
  in.expectEnd();
  try {
    c.validate("network");
    k.validate("network.intrinsics");
    vol.validate("network.volume");
    core::require(std::isfinite(m.conventions.depth_scale) && m.conventions.depth_scale > 0, "network.depth_scale",
                  "must be positive");
  } catch (const Error& e) {
    in.fail(std::string("incompatible model: ") + e.what());
  }
  return m;
}

}  // namespace scx::learning
