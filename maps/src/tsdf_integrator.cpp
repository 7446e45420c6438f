#include "scx/maps/tsdf_integrator.h"

#include <cmath>

#include "frame_size.h"
#include "tsdf_integration.h"

namespace scx::maps {
namespace {

struct IntegratorEntry {
  const char* name;
  std::unique_ptr<TsdfIntegrator> (*make)(const TsdfIntegratorOptions&);
};

// The registration table: adding an integrator is one line here.
constexpr IntegratorEntry kIntegrators[] = {
    {"projective", internal::makeProjectiveIntegrator},
    {"merged", internal::makeMergedIntegrator},
};

// The two halves of a central tangent may bend by at most ~18 deg (a smooth surface; a row of pixels
// on a plane gives a straight line).
constexpr float kMinTangentCosine = 0.95f;

}  // namespace

const std::vector<std::string>& tsdfIntegratorKinds() {
  static const std::vector<std::string> kinds = [] {
    std::vector<std::string> out;
    for (const auto& e : kIntegrators) out.emplace_back(e.name);
    return out;
  }();
  return kinds;
}

std::unique_ptr<TsdfIntegrator> makeTsdfIntegrator(const TsdfIntegratorOptions& options) {
  options.validate("tsdf.integrator");
  for (const auto& e : kIntegrators)
    if (options.kind == e.name) return e.make(options);
  return nullptr;  // unreachable: validate() refuses unknown kinds
}

void TsdfIntegratorOptions::read(core::ConfigNode node) {
  node.getChoice("kind", kind, tsdfIntegratorKinds());
  node.get("truncation_voxels", truncation_voxels);
  node.getChoice("weighting", weighting, {"constant", "depth"});
  node.get("weight_dropoff", weight_dropoff);
  node.get("max_weight", max_weight);
  node.get("max_range", max_range);
  node.get("carve_free_space", carve_free_space);
  node.get("normal_correction", normal_correction);
  node.get("threads", threads);
  node.finish();
  validate(node.path());
}

void TsdfIntegratorOptions::validate(const std::string& path) const {
  const auto at = [&](const char* key) { return path.empty() ? std::string(key) : path + "." + key; };
  bool known = false;
  std::string list;
  for (const auto& e : kIntegrators) {
    known |= kind == e.name;
    list += (list.empty() ? "" : ", ") + std::string(e.name);
  }
  core::require(known, at("kind"), "unknown value '" + kind + "'; expected one of " + list);
  core::require(weighting == "constant" || weighting == "depth", at("weighting"),
                "unknown value '" + weighting + "'; expected one of constant, depth");
  core::require(std::isfinite(truncation_voxels) && truncation_voxels >= 1.0, at("truncation_voxels"),
                "must be at least 1");
  core::require(!weight_dropoff || truncation_voxels > 1.0, at("weight_dropoff"),
                "needs truncation_voxels above 1 (weights fall from -1 voxel to -truncation)");
  core::require(std::isfinite(max_weight) && max_weight > 0.0, at("max_weight"), "must be positive");
  core::require(std::isfinite(max_range) && max_range > 0.0, at("max_range"), "must be positive");
  core::require(threads >= 1 && threads <= 256, at("threads"), "must be in [1, 256]");
  core::require(threads == 1 || kind == "projective", at("threads"),
                "only the projective integrator runs on several threads");
}

namespace internal {
namespace {

// The normal at pixel (u, v), a return, from the returns of its neighbours: central tangents where
// the surface runs on smoothly through both neighbours on an image axis (at depth edges and
// silhouettes the normal would be made up); one-sided where one neighbour has no return or lies
// outside the image (a surface leaving the range or the view is still a surface). Leaves `out` as it
// is where the neighbours give none.
void estimateNormal(const core::DepthFrame& frame, const PixelImage& image, int u, int v, SurfaceNormal& out) {
  const int w = frame.intrinsics.width, h = frame.intrinsics.height;
  const Eigen::Vector3f p = image.point(u, v, frame.at(u, v));
  constexpr float kTangentCosine2 = kMinTangentCosine * kMinTangentCosine;
  const auto tangent = [&](int du, int dv, Eigen::Vector3f& t) {
    const int u0 = u - du, v0 = v - dv, u1 = u + du, v1 = v + dv;
    const float z0 = u0 >= 0 && v0 >= 0 ? frame.at(u0, v0) : 0.0f;
    const float z1 = u1 < w && v1 < h ? frame.at(u1, v1) : 0.0f;
    const Eigen::Vector3f a = z0 > 0.0f ? Eigen::Vector3f(p - image.point(u0, v0, z0)) : Eigen::Vector3f::Zero();
    const Eigen::Vector3f b = z1 > 0.0f ? Eigen::Vector3f(image.point(u1, v1, z1) - p) : Eigen::Vector3f::Zero();
    t = a + b;
    if (z0 <= 0.0f || z1 <= 0.0f) return z0 > 0.0f || z1 > 0.0f;
    const float ab = a.dot(b);
    return ab > 0.0f && ab * ab >= kTangentCosine2 * a.squaredNorm() * b.squaredNorm();
  };
  Eigen::Vector3f tu, tv;
  if (!tangent(1, 0, tu) || !tangent(0, 1, tv)) return;
  const Eigen::Vector3f n = tu.cross(tv);
  const float n2 = n.squaredNorm();
  if (n2 <= 0.0f) return;
  const float inv = 1.0f / std::sqrt(n2);
  const float cosine = n.dot(p) * inv / p.norm();
  out.n = n * (cosine > 0.0f ? -inv : inv);
  out.cosine = std::abs(cosine);
}

}  // namespace

TsdfUpdate::TsdfUpdate(const TsdfIntegratorOptions& options, double voxel)
    : truncation(static_cast<float>(options.truncation_voxels * voxel)),
      voxel_size(static_cast<float>(voxel)),
      max_weight(static_cast<float>(options.max_weight)),
      max_range(static_cast<float>(options.max_range)),
      constant_weight(options.weighting == "constant"),
      dropoff(options.weight_dropoff),
      carve(options.carve_free_space) {}

void preparePixels(const core::DepthFrame& frame, const TsdfIntegratorOptions& options, PixelImage& image) {
  requireFrameSize(frame, "TSDF integrator");
  const core::CameraIntrinsics& k = frame.intrinsics;
  const int w = k.width;
  const int h = k.height;
  std::vector<PixelSample>& pixels = image.pixels;
  pixels.resize(static_cast<size_t>(w) * h);
  image.ray_x.resize(w);
  image.ray_y.resize(h);
  for (int u = 0; u < w; ++u) image.ray_x[u] = static_cast<float>((u + 0.5 - k.cx) / k.fx);
  for (int v = 0; v < h; ++v) image.ray_y[v] = static_cast<float>((v + 0.5 - k.cy) / k.fy);
  const float range2 = static_cast<float>(options.max_range * options.max_range);
  for (int v = 0; v < h; ++v)
    for (int u = 0; u < w; ++u) {
      const float z = frame.at(u, v);
      PixelSample& s = pixels[static_cast<size_t>(v) * w + u];
      s.depth = (z > 0.0f && image.point(u, v, z).squaredNorm() <= range2) ? z : 0.0f;
      s.normal.cosine = -1.0f;
      if (options.normal_correction && s.depth > 0.0f) estimateNormal(frame, image, u, v, s.normal);
    }
  // The nearest return in the 3 x 3 pixels around, separably (along rows into row_min, then along
  // columns), on depths with no return at infinity.
  std::vector<float>& key = image.depth_key;
  key.resize(pixels.size());
  for (size_t i = 0; i < pixels.size(); ++i) key[i] = pixels[i].depth > 0.0f ? pixels[i].depth : INFINITY;
  const auto nearer = [&](uint32_t a, uint32_t b) { return key[b] < key[a] ? b : a; };
  std::vector<uint32_t>& row_min = image.row_min;
  row_min.resize(pixels.size());
  for (int v = 0; v < h; ++v) {
    const uint32_t first = static_cast<uint32_t>(v * w), last = first + static_cast<uint32_t>(w - 1);
    row_min[first] = nearer(first, std::min(first + 1, last));
    for (uint32_t i = first + 1; i < last; ++i) row_min[i] = nearer(nearer(i - 1, i), i + 1);
    row_min[last] = nearer(last, std::max(last, first + 1) - 1);
  }
  const uint32_t stride = static_cast<uint32_t>(w), end = static_cast<uint32_t>(pixels.size());
  for (uint32_t i = 0; i < end; ++i) {
    const uint32_t up = row_min[i >= stride ? i - stride : i], down = row_min[i + stride < end ? i + stride : i];
    const uint32_t m = nearer(nearer(up, row_min[i]), down);
    pixels[i].nearest = key[m] < INFINITY ? m : UINT32_MAX;
  }
}

}  // namespace internal
}  // namespace scx::maps
