#include "scx/sim/depth_camera.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <embree3/rtcore.h>

#include "scx/core/error.h"

namespace scx::sim {

struct RayScene::Impl {
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
  std::vector<uint8_t> labels;
  std::vector<Eigen::Vector3f> normals;  // unit geometric normal per triangle

  ~Impl() {
    if (scene) rtcReleaseScene(scene);
    if (device) rtcReleaseDevice(device);
  }
};

RayScene::RayScene(const World& world) : impl_(std::make_unique<Impl>()) {
  const TriangleSoup soup = world.triangulate();
  if (soup.triangles.empty()) throw Error("ray scene: world '" + world.name + "' has no triangles");
  // One builder thread: the BVH, and with it the order of ties between coplanar faces, is then the
  // same on every run.
  impl_->device = rtcNewDevice("threads=1");
  if (!impl_->device) throw Error("ray scene: cannot create an Embree device");
  impl_->scene = rtcNewScene(impl_->device);
  rtcSetSceneBuildQuality(impl_->scene, RTC_BUILD_QUALITY_HIGH);
  RTCGeometry geometry = rtcNewGeometry(impl_->device, RTC_GEOMETRY_TYPE_TRIANGLE);
  auto* vb = static_cast<float*>(rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                         3 * sizeof(float), soup.vertices.size()));
  auto* ib = static_cast<unsigned*>(rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                                            3 * sizeof(unsigned), soup.triangles.size()));
  for (size_t i = 0; i < soup.vertices.size(); ++i)
    for (int k = 0; k < 3; ++k) vb[3 * i + k] = soup.vertices[i][k];
  impl_->normals.reserve(soup.triangles.size());
  for (size_t i = 0; i < soup.triangles.size(); ++i) {
    const Eigen::Vector3i& t = soup.triangles[i];
    for (int k = 0; k < 3; ++k) ib[3 * i + k] = static_cast<unsigned>(t[k]);
    const Eigen::Vector3f n =
        (soup.vertices[t[1]] - soup.vertices[t[0]]).cross(soup.vertices[t[2]] - soup.vertices[t[0]]);
    impl_->normals.push_back(n.norm() > 0 ? n.normalized() : Eigen::Vector3f::UnitZ());
  }
  rtcCommitGeometry(geometry);
  rtcAttachGeometry(impl_->scene, geometry);
  rtcReleaseGeometry(geometry);
  rtcCommitScene(impl_->scene);
  impl_->labels = soup.labels;
}

RayScene::~RayScene() = default;

bool RayScene::cast(const Eigen::Vector3f& origin, const Eigen::Vector3f& direction, float t_max, Hit& hit) const {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRayHit rh;
  rh.ray.org_x = origin.x();
  rh.ray.org_y = origin.y();
  rh.ray.org_z = origin.z();
  rh.ray.dir_x = direction.x();
  rh.ray.dir_y = direction.y();
  rh.ray.dir_z = direction.z();
  rh.ray.tnear = 0.0f;
  rh.ray.tfar = t_max;
  rh.ray.mask = 0xFFFFFFFFu;
  rh.ray.flags = 0;
  rh.ray.time = 0.0f;
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(impl_->scene, &context, &rh);
  if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return false;
  hit.t = rh.ray.tfar;
  hit.label = impl_->labels[rh.hit.primID];
  hit.normal = impl_->normals[rh.hit.primID];
  return true;
}

void RayScene::castPacket(const Eigen::Vector3f& origin, const Eigen::Vector3f* directions, const float* t_max,
                          int count, Hit* hits) const {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
  alignas(64) RTCRayHit16 rh;
  alignas(64) int valid[kPacket];
  for (int k = 0; k < kPacket; ++k) {
    const bool used = k < count;
    valid[k] = used ? -1 : 0;
    rh.ray.org_x[k] = origin.x();
    rh.ray.org_y[k] = origin.y();
    rh.ray.org_z[k] = origin.z();
    rh.ray.dir_x[k] = used ? directions[k].x() : 0.0f;
    rh.ray.dir_y[k] = used ? directions[k].y() : 0.0f;
    rh.ray.dir_z[k] = used ? directions[k].z() : 1.0f;
    rh.ray.tnear[k] = 0.0f;
    rh.ray.tfar[k] = used ? t_max[k] : 0.0f;
    rh.ray.mask[k] = 0xFFFFFFFFu;
    rh.ray.flags[k] = 0;
    rh.ray.time[k] = 0.0f;
    rh.ray.id[k] = static_cast<unsigned>(k);
    rh.hit.geomID[k] = RTC_INVALID_GEOMETRY_ID;
    rh.hit.instID[0][k] = RTC_INVALID_GEOMETRY_ID;
  }
  rtcIntersect16(valid, impl_->scene, &context, &rh);
  for (int k = 0; k < count; ++k) {
    Hit& h = hits[k];
    if (rh.hit.geomID[k] == RTC_INVALID_GEOMETRY_ID) {
      h = Hit{};
      continue;
    }
    h.t = rh.ray.tfar[k];
    h.label = impl_->labels[rh.hit.primID[k]];
    h.normal = impl_->normals[rh.hit.primID[k]];
  }
}

void DepthNoiseOptions::check(const std::string& path) const {
  core::require(grazing_start_deg < grazing_full_deg, path + ".grazing_start_deg", "must be below grazing_full_deg");
}

core::CameraIntrinsics DepthCameraOptions::intrinsics() const {
  return core::CameraIntrinsics::fromHorizontalFov(width, height, hfov_deg * M_PI / 180.0, max_range);
}

DepthCamera::DepthCamera(const RayScene& scene, const DepthCameraOptions& options)
    : scene_(scene), options_(options), intrinsics_(options.intrinsics()) {
  options_.validate("camera");
}

core::DepthFrame DepthCamera::render(const Eigen::Isometry3d& T_W_C, double time, core::Rng* rng) const {
  if (options_.noise.enabled && !rng) throw Error("depth camera: noise is enabled but no random engine was given");
  const int w = intrinsics_.width, h = intrinsics_.height;
  const size_t n = static_cast<size_t>(w) * h;
  core::DepthFrame frame;
  frame.time = time;
  frame.T_W_C = T_W_C;
  frame.intrinsics = intrinsics_;
  frame.depth.assign(n, 0.0f);
  frame.labels.assign(n, 0);
  std::vector<float> cos_incidence(n, 1.0f);

  // 4 x 4 pixel tiles: one packet of nearly parallel rays each.
  const Eigen::Matrix3f R = T_W_C.linear().cast<float>();
  const Eigen::Vector3f origin = T_W_C.translation().cast<float>();
  Eigen::Vector3f directions[RayScene::kPacket];
  float t_max[RayScene::kPacket];
  size_t pixel[RayScene::kPacket];
  RayScene::Hit hits[RayScene::kPacket];
  for (int v0 = 0; v0 < h; v0 += 4)
    for (int u0 = 0; u0 < w; u0 += 4) {
      int count = 0;
      for (int v = v0; v < std::min(v0 + 4, h); ++v)
        for (int u = u0; u < std::min(u0 + 4, w); ++u) {
          const Eigen::Vector3f ray = intrinsics_.pixelRay(u, v).cast<float>();  // z = 1: t is the depth
          directions[count] = R * ray;
          t_max[count] = static_cast<float>(intrinsics_.max_range) / ray.norm();
          pixel[count++] = static_cast<size_t>(v) * w + u;
        }
      scene_.castPacket(origin, directions, t_max, count, hits);
      for (int k = 0; k < count; ++k) {
        if (hits[k].t <= 0.0f) continue;
        frame.depth[pixel[k]] = hits[k].t;
        frame.labels[pixel[k]] = hits[k].label;
        cos_incidence[pixel[k]] = std::abs(hits[k].normal.dot(directions[k].normalized()));
      }
    }
  if (!options_.noise.enabled) return frame;

  const auto& noise = options_.noise;
  const double start = noise.grazing_start_deg * M_PI / 180.0, full = noise.grazing_full_deg * M_PI / 180.0;
  for (size_t i = 0; i < n; ++i) {
    float& depth = frame.depth[i];
    if (depth <= 0.0f) continue;
    // Two draws per hit pixel in raster order, so a seed gives the same noise on every run.
    const double gauss = rng->normal();
    const double drop = rng->uniform();
    const double angle = std::acos(std::min(1.0f, cos_incidence[i]));
    const double p_drop = std::clamp((angle - start) / (full - start), 0.0, 1.0);
    depth += static_cast<float>(gauss * (noise.axial_base + noise.axial_quadratic * depth * depth));
    if (drop < p_drop || depth <= 0.0f) {
      depth = 0.0f;
      frame.labels[i] = 0;
    }
  }
  return frame;
}

}  // namespace scx::sim
