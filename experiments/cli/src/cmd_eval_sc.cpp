// scx eval-sc --model (MODEL | geometric) --data DIR [--json] [--threads T]
// Table II figures of a scene-completion model on a dataset (learning/evaluation.h).
#include <cmath>
#include <cstdio>
#include <iostream>

#include <nlohmann/json.hpp>

#include "commands.h"
#include "scx/learning/evaluation.h"
#include "scx/learning/geometric_predictor.h"
#include "scx/learning/network_predictor.h"

namespace scx::experiments {
namespace {

nlohmann::json countsJson(const learning::BinaryCounts& b) {
  return {
      {"precision", b.precision()}, {"recall", b.recall()}, {"iou", b.iou()}, {"tp", b.tp}, {"fp", b.fp}, {"fn", b.fn}};
}

}  // namespace

void addEvalScCommand(CLI::App& app) {
  struct Args {
    std::string model, data;
    bool json = false;
    int threads = 1;
    size_t max_samples = 0;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand("eval-sc", "evaluate scene completion (Table II figures)");
  cmd->add_option("--model", args->model, "model file, or 'geometric' for the plane-extension baseline")->required();
  cmd->add_option("--data", args->data, "dataset directory")->required();
  cmd->add_flag("--json", args->json, "print one JSON object");
  cmd->add_option("--threads", args->threads, "LibTorch threads");
  cmd->add_option("--max-samples", args->max_samples, "evaluate at most this many samples (0 = all)");
  cmd->callback([args] {
    const learning::ScDataset data = learning::loadDataset(args->data, args->max_samples);
    std::unique_ptr<learning::ScPredictor> predictor;
    if (args->model == "geometric") {
      predictor = std::make_unique<learning::GeometricPredictor>(data.volume);
    } else {
      learning::NetworkOptions options;
      options.model = args->model;
      options.threads = args->threads;
      predictor = learning::NetworkPredictor::fromOptions(options, data.volume);
    }
    const learning::ScEvaluation e = learning::evaluate(*predictor, data, [&](size_t done, size_t total) {
      if (!args->json) std::fprintf(stderr, "\r%zu/%zu", done, total);
    });
    // The headline figures are SSCNet's protocol (Table II): occluded voxels in the frustum of the
    // camera's room (learning/camera_room.h; NYU labels the rest 255). `all_labelled` also counts the
    // neighbouring rooms behind walls, which exploration extrapolates into.
    nlohmann::json j = countsJson(e.occluded_in_room);
    j["outside_frustum"] = countsJson(e.outside_in_room);
    j["all_labelled"] = countsJson(e.occluded);
    j["all_labelled"]["outside_frustum"] = countsJson(e.outside);
    j["fps"] = e.fps();
    j["frames"] = e.frames;
    j["threads"] = args->threads;
    j["model"] = args->model;
    nlohmann::json classes = nlohmann::json::object();
    for (int c = 1; c < core::kNumClasses; ++c)
      classes[core::className(c)] = std::isnan(e.classIou(c)) ? nlohmann::json(nullptr) : nlohmann::json(e.classIou(c));
    j["class_iou"] = classes;
    j["mean_class_iou"] = e.meanClassIou();
    if (args->json) {
      std::cout << j.dump() << "\n";
      return;
    }
    std::fprintf(stderr, "\n");
    std::printf("%s on %s (%zu frames)\n", args->model.c_str(), args->data.c_str(), e.frames);
    auto print = [](const char* what, const learning::BinaryCounts& b) {
      std::printf("%s P_o %.3f  R_o %.3f  IoU %.3f\n", what, b.precision(), b.recall(), b.iou());
    };
    std::printf("in the camera's room (SSCNet's protocol):\n");
    print("occluded in frustum:", e.occluded_in_room);
    print("outside frustum:    ", e.outside_in_room);
    std::printf("all labelled voxels (also the rooms behind walls):\n");
    print("occluded in frustum:", e.occluded);
    print("outside frustum:    ", e.outside);
    std::printf("class IoU (occluded in frustum):");
    for (int c = 1; c < core::kNumClasses; ++c) std::printf(" %s %.3f", core::className(c).c_str(), e.classIou(c));
    std::printf("\nmean class IoU %.3f   fps %.1f (%d threads)\n", e.meanClassIou(), e.fps(), args->threads);
  });
}

}  // namespace scx::experiments
