#include <cmath>

#include <gtest/gtest.h>

#include "scx/core/error.h"
#include "scx/core/pose.h"
#include "scx/core/semantic_class.h"
#include "scx/sim/depth_camera.h"
#include "scx/sim/world_loader.h"
#include "world_files.h"

using namespace scx;

namespace {

// Depth (z along the optical axis) of the first interior face of the box [lo, hi] hit from inside.
double analyticDepth(const Eigen::Vector3d& origin, const Eigen::Vector3d& dir_world, const Eigen::Vector3d& lo,
                     const Eigen::Vector3d& hi) {
  double t = INFINITY;
  for (int a = 0; a < 3; ++a) {
    if (dir_world[a] > 0) t = std::min(t, (hi[a] - origin[a]) / dir_world[a]);
    if (dir_world[a] < 0) t = std::min(t, (lo[a] - origin[a]) / dir_world[a]);
  }
  return t;
}

sim::World closedRoom() { return sim::loadWorldFile(test::writeWorldFile("camera_room.yaml", test::kClosedRoomYaml)); }

}  // namespace

TEST(DepthCamera, BoxRoomMatchesAnalyticDepth) {
  const sim::World world = closedRoom();
  const sim::RayScene scene(world);
  for (const auto& [w, h] : {std::pair{160, 120}, std::pair{640, 480}}) {
    sim::DepthCameraOptions options;
    options.width = w;
    options.height = h;
    const sim::DepthCamera camera(scene, options);
    EXPECT_NEAR(camera.intrinsics().verticalFov() * 180 / M_PI, 73.74, 0.01);
    const Eigen::Isometry3d T = core::cameraPose({1.3, 1.1, 1.4}, 0.6, 0.2);
    const core::DepthFrame f = camera.render(T, 2.0);
    ASSERT_NO_THROW(f.validate("frame"));
    double worst = 0;
    for (int v = 0; v < h; ++v)
      for (int u = 0; u < w; ++u) {
        const Eigen::Vector3d d = T.linear() * camera.intrinsics().pixelRay(u, v);
        const double expected = analyticDepth(T.translation(), d, {0, 0, 0}, {4, 3, 2.5});
        worst = std::max(worst, std::abs(f.at(u, v) - expected));
      }
    EXPECT_LT(worst, 1e-3) << w << "x" << h;
  }
}

TEST(DepthCamera, LabelsAndRangeLimit) {
  const sim::World world = closedRoom();
  const sim::RayScene scene(world);
  sim::DepthCameraOptions options;
  options.max_range = 1.5;
  const sim::DepthCamera camera(scene, options);
  // Looking along +x from x = 2: the wall at x = 4 is 2 m away, beyond 1.5 m: no return in the centre.
  const core::DepthFrame far = camera.render(core::cameraPose({2.0, 1.5, 1.25}, 0.0), 0.0);
  EXPECT_EQ(far.at(80, 60), 0.0f);
  EXPECT_EQ(far.labels[60 * 160 + 80], 0);
  // From x = 3 the wall is 1 m away.
  const core::DepthFrame near = camera.render(core::cameraPose({3.0, 1.5, 1.25}, 0.0), 0.0);
  EXPECT_NEAR(near.at(80, 60), 1.0, 1e-4);
  EXPECT_EQ(near.labels[60 * 160 + 80], static_cast<uint8_t>(core::SemanticClass::Wall));
  // Looking straight down at the floor (pitch 90 deg).
  const core::DepthFrame down = camera.render(core::cameraPose({2.0, 1.5, 1.0}, 0.0, M_PI / 2), 0.0);
  EXPECT_NEAR(down.at(80, 60), 1.0, 1e-4);
  EXPECT_EQ(down.labels[60 * 160 + 80], static_cast<uint8_t>(core::SemanticClass::Floor));
}

TEST(DepthCamera, NoiseIsSeededAndHasTheModelledSpread) {
  const sim::World world = closedRoom();
  const sim::RayScene scene(world);
  sim::DepthCameraOptions options;
  options.noise.enabled = true;
  const sim::DepthCamera noisy(scene, options);
  options.noise.enabled = false;
  const sim::DepthCamera exact(scene, options);
  const Eigen::Isometry3d T = core::cameraPose({1.0, 1.5, 1.25}, 0.0);  // the wall at x = 4 is 3 m ahead
  core::Rng a(5), b(5), c(6);
  const core::DepthFrame fa = noisy.render(T, 0.0, &a), fb = noisy.render(T, 0.0, &b), fc = noisy.render(T, 0.0, &c);
  EXPECT_EQ(fa.depth, fb.depth);
  EXPECT_NE(fa.depth, fc.depth);
  EXPECT_THROW(noisy.render(T, 0.0, nullptr), Error);

  const core::DepthFrame truth = exact.render(T, 0.0);
  // Central pixels all see the wall head-on at ~3 m: sigma = 0.0012 + 0.0019 * z^2.
  double sum = 0, sum2 = 0, sigma = 0;
  int n = 0;
  for (int v = 50; v < 70; ++v)
    for (int u = 60; u < 100; ++u) {
      const double e = fa.at(u, v) - truth.at(u, v);
      sum += e;
      sum2 += e * e;
      sigma += 0.0012 + 0.0019 * truth.at(u, v) * truth.at(u, v);
      ++n;
    }
  sigma /= n;
  EXPECT_NEAR(sum / n, 0.0, 3 * sigma / std::sqrt(n));
  EXPECT_NEAR(std::sqrt(sum2 / n), sigma, 0.1 * sigma);

  // Dropouts: from 8 cm above the floor, floor pixels just below the horizon are seen at more than
  // 88 deg incidence and all drop out; pixels under 70 deg never do.
  const Eigen::Isometry3d low = core::cameraPose({1.0, 1.5, 0.08}, 0.0);
  core::Rng d(9);
  const core::DepthFrame fl = noisy.render(low, 0.0, &d), tl = exact.render(low, 0.0);
  size_t grazing = 0, dropped_grazing = 0, head_on = 0, dropped_head_on = 0;
  for (size_t i = 0; i < fl.depth.size(); ++i) {
    if (tl.labels[i] != static_cast<uint8_t>(core::SemanticClass::Floor)) continue;
    const Eigen::Vector3d ray =
        (low.linear() * exact.intrinsics().pixelRay(static_cast<int>(i % 160), static_cast<int>(i / 160))).normalized();
    const double incidence = std::acos(std::abs(ray.z())) * 180 / M_PI;
    if (incidence > 88.0) ++grazing, dropped_grazing += fl.depth[i] == 0.0f;
    if (incidence < 70.0) ++head_on, dropped_head_on += fl.depth[i] == 0.0f;
  }
  EXPECT_GT(grazing, 0u);
  EXPECT_EQ(dropped_grazing, grazing);
  EXPECT_GT(head_on, 0u);
  EXPECT_EQ(dropped_head_on, 0u);
}
