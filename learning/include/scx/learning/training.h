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

struct TrainerOptions {
  double learning_rate = 1e-3;
  double weight_decay = 0.0;

  void validate(const std::string& path) const;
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

struct TrainOptions {
  std::string data;              // training shards
  std::string val;               // validation shards
  std::string out;               // the model file
  bool resume = false;
  int epochs = 10;
  int batch = 4;
  int threads = 1;
  uint64_t seed = 0;             // initial weights and the shuffling of every epoch
  size_t max_train_samples = 0;  // 0 = all
  size_t val_samples = 200;      // validation samples evaluated every epoch (0 = all)
  // "constant", or "cosine": from trainer.learning_rate at step 0 of epoch 0 down to
  // lr_final_fraction x that at the end of the last epoch, a function of (epoch, step) only, so that
  // a resumed run follows the same curve.
  std::string lr_schedule = "constant";
  double lr_final_fraction = 0.05;
  double depth_scale = 5.0;
  NetworkConfig network;
  TrainerOptions trainer;

  void validate(const std::string& path) const;
  // The learning rate of step `step` (0-based) of `epoch` (0-based), with `steps` steps per epoch.
  double learningRate(int epoch, size_t step, size_t steps) const;
};

struct EpochReport {
  int epoch = 0;                 // 1-based
  double train_loss = 0.0;       // mean over the epoch's steps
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
