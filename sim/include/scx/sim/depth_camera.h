#pragma once
// The simulated depth camera: a pinhole camera ray cast with Embree against the world's triangles,
// returning depth and the class of each pixel, with an optional noise model.
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "scx/core/depth_frame.h"
#include "scx/core/options.h"
#include "scx/core/rng.h"
#include "scx/core/shared_defaults.h"
#include "scx/sim/world.h"

namespace scx::sim {

// Axial noise sigma = axial_base + axial_quadratic * z^2, and dropouts (depth 0) with probability
// growing as the incidence angle passes grazing_start.
struct DepthNoiseOptions : core::Options<DepthNoiseOptions> {
  bool enabled = false;
  double axial_base = 0.0012;
  double axial_quadratic = 0.0019;
  double grazing_start_deg = 70.0;
  double grazing_full_deg = 88.0;

  template <class V>
  void fields(V& v) {
    using core::Range;
    v.flag("enabled", enabled, "noise and dropouts on");
    v.number("axial_base", axial_base, Range::nonNegative(), "m", "constant part of the axial sigma");
    v.number("axial_quadratic", axial_quadratic, Range::nonNegative(), "1/m",
             "part of the axial sigma growing with z^2");
    v.number("grazing_start_deg", grazing_start_deg, Range::open(0, 90), "deg", "incidence angle where dropouts begin");
    v.number("grazing_full_deg", grazing_full_deg, Range::openClosed(0, 90), "deg",
             "incidence angle where every pixel drops out");
  }
  void check(const std::string& path) const;
};

struct DepthCameraOptions : core::Options<DepthCameraOptions> {
  int width = 160;
  int height = 120;
  double hfov_deg = 90.0;  // 90 x 73.7 deg at 4:3 (the paper's Table I)
  double max_range = core::kSensorRange;
  DepthNoiseOptions noise;

  core::CameraIntrinsics intrinsics() const;
  template <class V>
  void fields(V& v) {
    using core::Range;
    v.number("width", width, Range::closed(1, 8192), "px", "image width");
    v.number("height", height, Range::closed(1, 8192), "px", "image height");
    v.number("hfov_deg", hfov_deg, Range::open(1, 179), "deg", "horizontal field of view");
    v.number("max_range", max_range, Range::positive(), "m", "along the ray");
    v.section("noise", noise);
  }
};

// The world's triangles in an Embree scene. Thread-safe for concurrent casts once built.
class RayScene {
 public:
  explicit RayScene(const World& world);
  ~RayScene();
  RayScene(const RayScene&) = delete;
  RayScene& operator=(const RayScene&) = delete;

  struct Hit {
    float t = 0.0f;  // ray parameter (distance for a unit direction)
    uint8_t label = 0;
    Eigen::Vector3f normal = Eigen::Vector3f::Zero();  // geometric normal, unit length
  };
  // Casts one ray; false when nothing is hit in (0, t_max].
  bool cast(const Eigen::Vector3f& origin, const Eigen::Vector3f& direction, float t_max, Hit& hit) const;
  // Casts up to kPacket rays sharing one origin as one coherent Embree packet; hits[i].t = 0 where
  // ray i hits nothing within t_max[i]. Directions need not be unit length: t is in their units.
  static constexpr int kPacket = 16;
  void castPacket(const Eigen::Vector3f& origin, const Eigen::Vector3f* directions, const float* t_max, int count,
                  Hit* hits) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

class DepthCamera {
 public:
  DepthCamera(const RayScene& scene, const DepthCameraOptions& options);

  const core::CameraIntrinsics& intrinsics() const { return intrinsics_; }
  // Renders from T_W_C at `time`. Noise (when enabled) draws from `rng`, which must then be non-null.
  core::DepthFrame render(const Eigen::Isometry3d& T_W_C, double time, core::Rng* rng = nullptr) const;

 private:
  const RayScene& scene_;
  DepthCameraOptions options_;
  core::CameraIntrinsics intrinsics_;
};

}  // namespace scx::sim
