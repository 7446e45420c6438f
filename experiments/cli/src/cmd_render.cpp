// scx render --world (FILE | seed:N) [--set key=value]... [--pose x,y,z,yaw] --out DIR
// --world takes what worldScenario (commands.h) takes, or seed:N for the default world of that seed.
// Writes depth.png (16-bit, millimetres, 0 = no return), depth.pfm (float metres), labels.png (class
// colours), class_ids.png (8-bit class ids, 255 = no return) and camera.yaml (intrinsics and T_W_C).
#include <cmath>
#include <iostream>

#include <yaml-cpp/emitter.h>

#include "commands.h"
#include "scx/core/error.h"
#include "scx/core/files.h"
#include "scx/core/image_io.h"
#include "scx/core/pose.h"
#include "scx/core/semantic_class.h"
#include "scx/sim/depth_camera.h"
#include "scx/sim/world_loader.h"

namespace scx::experiments {
namespace {

// class_ids.png where the ray hit nothing: the ignore label of the NYU classes.
constexpr uint8_t kNoReturn = 255;

struct RenderArgs {
  std::string world;
  std::vector<std::string> overrides;
  std::vector<double> pose;
  double pitch_deg = 0.0;
  std::string out;
  sim::DepthCameraOptions camera;
  uint64_t noise_seed = 0;
};

void writeCameraYaml(const std::string& path, const core::DepthFrame& frame) {
  YAML::Emitter e;
  const auto& k = frame.intrinsics;
  e << YAML::BeginMap << YAML::Key << "width" << YAML::Value << k.width << YAML::Key << "height" << YAML::Value
    << k.height << YAML::Key << "fx" << YAML::Value << k.fx << YAML::Key << "fy" << YAML::Value << k.fy << YAML::Key
    << "cx" << YAML::Value << k.cx << YAML::Key << "cy" << YAML::Value << k.cy << YAML::Key << "max_range"
    << YAML::Value << k.max_range << YAML::Key << "T_W_C" << YAML::Value << YAML::Flow << YAML::BeginSeq;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) e << frame.T_W_C.matrix()(r, c);
  e << YAML::EndSeq << YAML::EndMap;
  core::writeTextAtomic(path, std::string(e.c_str()) + "\n");
}

void runRender(const RenderArgs& args) {
  for (double v : args.pose)
    if (!std::isfinite(v)) throw Error("--pose: values must be finite");
  const bool seed = args.world.rfind("seed:", 0) == 0;
  std::vector<std::string> overrides = args.overrides;
  if (seed) overrides.insert(overrides.begin(), "world.seed=" + args.world.substr(5));
  const sim::World world = sim::loadWorld(worldScenario(seed ? "" : args.world, overrides).world);
  // Without --pose the camera sits at the world's start, looking along +x.
  const std::vector<double> pose =
      args.pose.empty() ? std::vector<double>{world.start.x(), world.start.y(), world.start.z(), 0.0} : args.pose;
  const sim::RayScene scene(world);
  const sim::DepthCamera camera(scene, args.camera);
  const Eigen::Isometry3d T_W_C = core::cameraPose(Eigen::Vector3d(pose[0], pose[1], pose[2]), pose[3] * M_PI / 180.0,
                                                   args.pitch_deg * M_PI / 180.0);
  core::Rng rng(args.noise_seed);
  const core::DepthFrame frame = camera.render(T_W_C, 0.0, &rng);

  const int w = frame.intrinsics.width, h = frame.intrinsics.height;
  std::vector<uint16_t> mm(frame.depth.size());
  std::vector<uint8_t> rgb(frame.depth.size() * 3), ids(frame.depth.size(), kNoReturn);
  for (size_t i = 0; i < frame.depth.size(); ++i) {
    mm[i] = static_cast<uint16_t>(std::lround(std::min(65.535f, frame.depth[i]) * 1000.0f));
    const auto c = frame.depth[i] > 0 ? core::classColor(frame.labels[i]) : std::array<uint8_t, 3>{0, 0, 0};
    std::copy(c.begin(), c.end(), rgb.begin() + 3 * i);
    if (frame.depth[i] > 0) ids[i] = frame.labels[i];
  }
  core::makeDirectories(args.out);
  core::writePngGray16(args.out + "/depth.png", w, h, mm);
  core::writePfm(args.out + "/depth.pfm", w, h, frame.depth);
  core::writePngRgb(args.out + "/labels.png", w, h, rgb);
  core::writePngGray8(args.out + "/class_ids.png", w, h, ids);
  writeCameraYaml(args.out + "/camera.yaml", frame);
  std::cout << "wrote " << args.out << "/{depth.png, depth.pfm, labels.png, class_ids.png, camera.yaml}\n";
}

}  // namespace

void addRenderCommand(CLI::App& app) {
  auto args = std::make_shared<RenderArgs>();
  CLI::App* cmd = app.add_subcommand("render", "render depth and classes of a world from a pose");
  cmd->add_option("--world", args->world, "world file (.yaml, .obj, .ply, .pcd), scenario, or seed:N")->required();
  cmd->add_option("--set", args->overrides, "override a config value: key.path=value (repeatable)");
  cmd->add_option("--pose", args->pose, "camera position and yaw: x,y,z,yaw_deg (default: the world's start, yaw 0)")
      ->delimiter(',')
      ->expected(4);
  cmd->add_option("--pitch", args->pitch_deg, "downward pitch [deg]");
  cmd->add_option("--width", args->camera.width, "image width [px]");
  cmd->add_option("--height", args->camera.height, "image height [px]");
  cmd->add_option("--hfov", args->camera.hfov_deg, "horizontal field of view [deg]");
  cmd->add_option("--range", args->camera.max_range, "maximum range [m]");
  cmd->add_flag("--noise", args->camera.noise.enabled, "apply the depth noise model");
  cmd->add_option("--noise-seed", args->noise_seed, "seed of the noise")->check(CLI::NonNegativeNumber);
  cmd->add_option("--out", args->out, "output directory")->required();
  cmd->callback([args] { runRender(*args); });
}

}  // namespace scx::experiments
