// scx train --data DIR --val DIR --out MODEL [--resume] [--epochs N] [--batch B] [--threads T] ...
// Trains the scene-completion network (learning/training.h), printing a progress bar with the running
// loss and the ETA, and one line per epoch with the validation figures.
#include <chrono>
#include <cstdio>
#include <iostream>

#include "commands.h"
#include "scx/learning/training.h"

namespace scx::experiments {
namespace {

std::string clock(double seconds) {
  const int s = static_cast<int>(seconds);
  char text[32];
  std::snprintf(text, sizeof(text), "%d:%02d:%02d", s / 3600, s / 60 % 60, s % 60);
  return text;
}

}  // namespace

void addTrainCommand(CLI::App& app) {
  auto o = std::make_shared<learning::TrainOptions>();
  CLI::App* cmd = app.add_subcommand("train", "train the scene-completion network");
  cmd->add_option("--data", o->data, "training dataset directory")->required();
  cmd->add_option("--val", o->val, "validation dataset directory")->required();
  cmd->add_option("--out", o->out, "model file (written after every epoch, with MODEL.state)")->required();
  cmd->add_flag("--resume", o->resume, "continue from MODEL and MODEL.state");
  cmd->add_option("--epochs", o->epochs, "total epochs");
  cmd->add_option("--batch", o->batch, "batch size");
  cmd->add_option("--threads", o->threads, "LibTorch threads");
  cmd->add_option("--seed", o->seed, "seed of the initial weights and the shuffling")->check(CLI::NonNegativeNumber);
  cmd->add_option("--lr", o->trainer.learning_rate, "Adam learning rate");
  cmd->add_option("--lr-schedule", o->lr_schedule, "constant, or cosine down to --lr-final x --lr over all epochs");
  cmd->add_option("--lr-final", o->lr_final_fraction,
                  "the cosine schedule's final learning rate, as a fraction of --lr");
  cmd->add_option("--max-samples", o->max_train_samples, "use at most this many training samples (0 = all)");
  cmd->add_option("--val-samples", o->val_samples, "validation samples per epoch (0 = all)");
  cmd->add_option("--depth-channels", o->network.depth_channels, "channels of the 2D depth branch");
  cmd->add_option("--trunk-channels", o->network.trunk_channels, "channels of the 3D trunk");
  cmd->add_option("--dilations", o->network.dilations, "dilation of every trunk block")->delimiter(',');
  cmd->add_flag("!--no-view-channels", o->network.view_channels, "drop the flipped-TSDF and visibility input planes");
  cmd->callback([o] {
    const auto start = std::chrono::steady_clock::now();
    learning::TrainCallbacks cb;
    cb.message = [](const std::string& m) { std::cout << m << std::endl; };
    int first_epoch = -1;
    size_t steps_done = 0;
    cb.step = [&, start](int epoch, size_t step, size_t steps, double loss) {
      if (first_epoch < 0) first_epoch = epoch;
      ++steps_done;
      const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      const size_t remaining = (static_cast<size_t>(o->epochs - epoch)) * steps + (steps - step);
      const double eta = elapsed / static_cast<double>(steps_done) * static_cast<double>(remaining);
      const int filled = static_cast<int>(30 * step / steps);
      std::fprintf(stderr, "\repoch %d/%d [%-30s] %zu/%zu loss %.4f ETA %s ", epoch, o->epochs,
                   std::string(filled, '#').c_str(), step, steps, loss, clock(eta).c_str());
    };
    cb.epoch = [](const learning::EpochReport& r) {
      std::fprintf(stderr, "\n");
      std::printf(
          "epoch %d train_loss %.4f val_loss %.4f val_occluded P %.3f R %.3f IoU %.3f val_outside IoU %.3f "
          "time %.0f s\n",
          r.epoch, r.train_loss, r.val_loss, r.val.occluded.precision(), r.val.occluded.recall(), r.val.occluded.iou(),
          r.val.outside.iou(), r.seconds);
      std::fflush(stdout);
    };
    learning::trainNetwork(*o, cb);
    std::cout << "wrote " << o->out << "\n";
  });
}

}  // namespace scx::experiments
