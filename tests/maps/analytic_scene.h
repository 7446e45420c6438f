#pragma once
// A world with an exact signed distance and an exact ray caster, for testing maps against analytic
// answers: the inside of a box room (walls of infinite thickness) holding solid boxes and spheres
// that touch neither each other nor the room, so that the signed distance is the minimum of the
// primitives' exact ones everywhere.
#include <cmath>
#include <limits>
#include <vector>

#include <Eigen/Geometry>

#include "scx/core/depth_frame.h"

namespace scx::test {

struct Sphere {
  Eigen::Vector3d center;
  double radius;
};

class AnalyticScene {
 public:
  Eigen::AlignedBox3d room;
  std::vector<Eigen::AlignedBox3d> boxes;
  std::vector<Sphere> spheres;

  // Positive in free space inside the room, negative inside walls and objects.
  double signedDistance(const Eigen::Vector3d& p) const {
    double d = -boxDistance(room, p);
    for (const auto& b : boxes) d = std::min(d, boxDistance(b, p));
    for (const auto& s : spheres) d = std::min(d, (p - s.center).norm() - s.radius);
    return d;
  }

  // The surface point nearest to p (p in free space).
  Eigen::Vector3d closestSurfacePoint(const Eigen::Vector3d& p) const {
    // Inside the room: the nearest wall face.
    Eigen::Vector3d best = p;
    double best_d = std::numeric_limits<double>::infinity();
    for (int axis = 0; axis < 3; ++axis)
      for (double face : {room.min()[axis], room.max()[axis]}) {
        if (std::abs(p[axis] - face) < best_d) {
          best_d = std::abs(p[axis] - face);
          best = p;
          best[axis] = face;
        }
      }
    for (const auto& b : boxes) {
      const Eigen::Vector3d q = p.cwiseMax(b.min()).cwiseMin(b.max());
      if ((q - p).norm() < best_d) {
        best_d = (q - p).norm();
        best = q;
      }
    }
    for (const auto& s : spheres) {
      const double d = (p - s.center).norm() - s.radius;
      if (d < best_d) {
        best_d = d;
        best = s.center + (p - s.center).normalized() * s.radius;
      }
    }
    return best;
  }

  // Nearest hit along o + t d, t > 0 (o inside the room, outside every object).
  double cast(const Eigen::Vector3d& o, const Eigen::Vector3d& d) const {
    double t_best = roomExit(room, o, d);
    for (const auto& b : boxes) t_best = std::min(t_best, boxEntry(b, o, d));
    for (const auto& s : spheres) t_best = std::min(t_best, sphereEntry(s, o, d));
    return t_best;
  }

  // Exact z-depth image; 0 where the hit lies beyond the intrinsics' max range.
  core::DepthFrame render(const Eigen::Isometry3d& T_W_C, const core::CameraIntrinsics& k) const {
    core::DepthFrame f;
    f.T_W_C = T_W_C;
    f.intrinsics = k;
    f.depth.resize(static_cast<size_t>(k.width) * k.height);
    for (int v = 0; v < k.height; ++v)
      for (int u = 0; u < k.width; ++u) {
        const Eigen::Vector3d ray = k.pixelRay(u, v);  // z = 1, so t is the depth
        const double t = cast(T_W_C.translation(), T_W_C.linear() * ray);
        f.depth[static_cast<size_t>(v) * k.width + u] = t * ray.norm() <= k.max_range ? static_cast<float>(t) : 0.0f;
      }
    return f;
  }

 private:
  static double boxDistance(const Eigen::AlignedBox3d& b, const Eigen::Vector3d& p) {
    const Eigen::Vector3d q = (p - b.center()).cwiseAbs() - 0.5 * b.sizes();
    return q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0);
  }
  static double roomExit(const Eigen::AlignedBox3d& b, const Eigen::Vector3d& o, const Eigen::Vector3d& d) {
    double t = std::numeric_limits<double>::infinity();
    for (int i = 0; i < 3; ++i) {
      if (d[i] > 0) t = std::min(t, (b.max()[i] - o[i]) / d[i]);
      if (d[i] < 0) t = std::min(t, (b.min()[i] - o[i]) / d[i]);
    }
    return t;
  }
  static double boxEntry(const Eigen::AlignedBox3d& b, const Eigen::Vector3d& o, const Eigen::Vector3d& d) {
    double t0 = 0.0, t1 = std::numeric_limits<double>::infinity();
    for (int i = 0; i < 3; ++i) {
      if (d[i] == 0.0) {
        if (o[i] < b.min()[i] || o[i] > b.max()[i]) return std::numeric_limits<double>::infinity();
        continue;
      }
      double a = (b.min()[i] - o[i]) / d[i], c = (b.max()[i] - o[i]) / d[i];
      if (a > c) std::swap(a, c);
      t0 = std::max(t0, a);
      t1 = std::min(t1, c);
    }
    return t0 <= t1 && t0 > 0.0 ? t0 : std::numeric_limits<double>::infinity();
  }
  static double sphereEntry(const Sphere& s, const Eigen::Vector3d& o, const Eigen::Vector3d& d) {
    const Eigen::Vector3d m = o - s.center;
    const double a = d.squaredNorm(), b = m.dot(d), c = m.squaredNorm() - s.radius * s.radius;
    const double disc = b * b - a * c;
    if (disc < 0.0) return std::numeric_limits<double>::infinity();
    const double t = (-b - std::sqrt(disc)) / a;
    return t > 0.0 ? t : std::numeric_limits<double>::infinity();
  }
};

// The test world: a 6 x 5 x 2.98 m room with two boxes and two spheres floating in it. No face lies
// on a plane of voxel centres (odd multiples of 0.04 m): a centre exactly on a silhouette edge is
// sampled by pixel rays passing on either side of it, a degenerate case that sets its error to the
// full truncation distance whatever the integrator.
inline AnalyticScene boxesAndSpheres() {
  AnalyticScene s;
  s.room = Eigen::AlignedBox3d(Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(6, 4.98, 2.98));
  s.boxes.emplace_back(Eigen::Vector3d(2.0, 1.5, 0.5), Eigen::Vector3d(2.98, 2.5, 1.3));
  s.boxes.emplace_back(Eigen::Vector3d(4.02, 3.02, 0.62), Eigen::Vector3d(4.62, 4.22, 1.82));
  s.spheres.push_back({Eigen::Vector3d(1.5, 3.5, 1.2), 0.5});
  s.spheres.push_back({Eigen::Vector3d(4.5, 1.4, 1.6), 0.4});
  return s;
}

}  // namespace scx::test

#include "scx/core/pose.h"

namespace scx::test {

// Camera poses that see every face of the test world: from high in the room's corners, from the
// middles of its walls and from low near the floor (under the objects) towards the centre, and from
// the middle of the free space in four directions.
inline std::vector<Eigen::Isometry3d> surveyPoses() {
  std::vector<Eigen::Isometry3d> poses;
  const Eigen::Vector3d centre(3.0, 2.5, 1.2);
  const Eigen::Vector3d spots[] = {{0.5, 0.5, 1.8}, {5.5, 0.5, 1.8}, {5.5, 4.5, 1.8}, {0.5, 4.5, 1.8},
                                   {3.0, 0.4, 0.9}, {5.6, 2.5, 0.9}, {3.0, 4.6, 0.9}, {0.4, 2.5, 0.9},
                                   {1.0, 1.0, 0.3}, {5.0, 1.0, 0.3}, {5.0, 4.0, 0.3}, {1.0, 4.0, 0.3}};
  for (const auto& p : spots) {
    const Eigen::Vector3d d = centre - p;
    poses.push_back(core::cameraPose(p, std::atan2(d.y(), d.x()), std::atan2(-d.z(), d.head<2>().norm())));
  }
  const Eigen::Vector3d middle(3.4, 2.9, 1.6);  // free: 0.5 m and more from every object
  for (int i = 0; i < 4; ++i) poses.push_back(core::cameraPose(middle, i * M_PI / 2 + 0.4, 0.2));
  return poses;
}

}  // namespace scx::test
