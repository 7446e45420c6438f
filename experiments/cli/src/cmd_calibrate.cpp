// scx calibrate --model MODEL --data DIR [--threads T]
// Chooses the network's empty-logit bias, then computes the class-wise confidences p(c) of
// eq:fusion_occupancy under it, on a (validation) dataset, and stores both in the model file
// (learning/calibration.h).
#include <cstdio>
#include <iostream>
#include <memory>

#include "commands.h"
#include "scx/learning/calibration.h"
#include "scx/learning/network_predictor.h"

namespace scx::experiments {

void addCalibrateCommand(CLI::App& app) {
  struct Args {
    std::string model, data;
    int threads = 1;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd =
      app.add_subcommand("calibrate", "choose the empty-logit bias and store class-wise confidences p(c) in a model");
  cmd->add_option("--model", args->model, "model file (rewritten with its calibration)")->required();
  cmd->add_option("--data", args->data, "validation dataset directory")->required();
  cmd->add_option("--threads", args->threads, "LibTorch threads");
  cmd->callback([args] {
    const learning::ScDataset data = learning::loadDataset(args->data);
    auto network = std::make_shared<learning::ScNetwork>(learning::ScNetwork::load(args->model));
    learning::setTorchThreads(args->threads);
    network->setEmptyLogitBias(0.0);
    learning::BiasSearch search;
    for (const auto& sample : data.samples)
      learning::accumulateBiasSearch(search, network->classPlanes(sample.frame), sample);
    for (size_t k = 0; k < search.biases.size(); ++k) {
      const learning::BinaryCounts &all = search.counts[k], &room = search.counts_in_room[k];
      std::printf(
          "empty-logit bias %.2f: P_o %.3f R_o %.3f IoU %.3f   in the camera's room: P_o %.3f R_o %.3f IoU %.3f\n",
          search.biases[k], all.precision(), all.recall(), all.iou(), room.precision(), room.recall(), room.iou());
    }
    network->setEmptyLogitBias(search.best());
    std::printf("chosen empty-logit bias %.2f\n", search.best());
    learning::NetworkPredictor predictor(network);
    const learning::Calibration calibration = learning::calibrate(predictor, data);
    const auto confidence = calibration.confidence();
    network->setClassConfidence(confidence);
    network->save(args->model);
    for (int c = 0; c < core::kNumClasses; ++c)
      std::printf("%-10s p(c) %.4f  (%llu voxels predicted)\n", core::className(c).c_str(), confidence[c],
                  static_cast<unsigned long long>(calibration.predicted[c]));
    std::cout << "wrote the calibration into " << args->model << "\n";
  });
}

}  // namespace scx::experiments
