#pragma once
// Training of the scene-completion network: Adam on the class-weighted, position-aware
// cross-entropy of learning/sc_network.h, a fixed seed, an explicit thread count, a checkpoint after
// every epoch (the model file plus MODEL.state with the optimizer and the epoch count, so that
// --resume continues exactly where the last finished epoch left off) and validation every epoch.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "scx/learning/dataset.h"
#include "scx/learning/evaluation.h"
#include "scx/learning/sc_network.h"

namespace scx::learning {

struct TrainerOptions : core::Options<TrainerOptions> {
  double learning_rate = 1e-3;
  double weight_decay = 0.0;

  template <class V>
  void fields(V& v) {
    v.number("learning_rate", learning_rate, core::Range::open(0, 1), "", "Adam's step size");
    v.number("weight_decay", weight_decay, core::Range::nonNegative(), "", "Adam's L2 penalty");
  }
};

// Optimisation steps of one network on batches of samples.
class Trainer {
 public:
  Trainer(ScNetwork& network, const TrainerOptions& options);
  ~Trainer();

  // One step on the batch; returns its loss before the update.
  double step(const std::vector<const ScSample*>& batch);
  // The loss of the batch without updating (no grad).
  double loss(const std::vector<const ScSample*>& batch);
  // Overrides the learning rate of the next steps (also the one a loaded state carries).
  void setLearningRate(double learning_rate);

  void saveState(const std::string& path, int epochs_done) const;
  // Restores the optimizer; returns the number of finished epochs (throws scx::Error naming the file).
  int loadState(const std::string& path);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

struct TrainOptions : core::Options<TrainOptions> {
  std::string data;
  std::string val;
  std::string out;
  bool resume = false;
  int epochs = 10;
  int batch = 4;
  int threads = 1;
  uint64_t seed = 0;
  size_t max_train_samples = 0;
  size_t val_samples = 200;
  // "constant", or "cosine": from trainer.learning_rate at step 0 of epoch 0 down to
  // lr_final_fraction x that at the end of the last epoch, a function of (epoch, step) only, so that
  // a resumed run follows the same curve.
  std::string lr_schedule = "constant";
  double lr_final_fraction = 0.05;
  double depth_scale = 5.0;
  NetworkConfig network;
  TrainerOptions trainer;

  static const std::vector<std::string>& lrSchedules();  // constant, cosine
  template <class V>
  void fields(V& v) {
    using core::Range;
    v.text("data", data, "the training shards' folder (required)");
    v.text("val", val, "the validation shards' folder (required)");
    v.text("out", out, "the model file (required)");
    v.flag("resume", resume, "continue from out's checkpoint");
    v.number("epochs", epochs, Range::atLeast(1), "", "epochs in all");
    v.number("batch", batch, Range::closed(1, 64), "", "samples per step");
    v.number("threads", threads, Range::closed(1, 256), "", "LibTorch threads");
    v.number("seed", seed, Range::nonNegative(), "", "initial weights and the shuffling of every epoch");
    v.number("max_train_samples", max_train_samples, Range::nonNegative(), "", "training samples used (0: all)");
    v.number("val_samples", val_samples, Range::nonNegative(), "", "validation samples per epoch (0: all)");
    v.choice("lr_schedule", lr_schedule, lrSchedules(), "the learning rate over the epochs");
    v.number("lr_final_fraction", lr_final_fraction, Range::openClosed(0, 1), "", "(cosine) the last rate's fraction");
    v.number("depth_scale", depth_scale, Range::positive(), "m", "the depth input is depth / depth_scale");
    v.section("network", network);
    v.section("trainer", trainer);
  }
  void check(const std::string& path) const;
  // The learning rate of step `step` (0-based) of `epoch` (0-based), with `steps` steps per epoch.
  double learningRate(int epoch, size_t step, size_t steps) const;
};

struct EpochReport {
  int epoch = 0;            // 1-based
  double train_loss = 0.0;  // mean over the epoch's steps
  double val_loss = 0.0;
  ScEvaluation val;
  double seconds = 0.0;
};

struct TrainCallbacks {
  // After every step: epoch (1-based), step within it, steps per epoch, the running mean loss.
  std::function<void(int epoch, size_t step, size_t steps, double loss)> step;
  std::function<void(const EpochReport&)> epoch;
  std::function<void(const std::string&)> message;
};

// Trains (or resumes) and writes the model after every epoch.
std::vector<EpochReport> trainNetwork(const TrainOptions& options, const TrainCallbacks& callbacks);

}  // namespace scx::learning
