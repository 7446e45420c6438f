#include "scx/learning/training.h"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "sc_network_module.h"
#include "scx/core/binary_io.h"
#include "scx/core/config.h"
#include "scx/core/error.h"
#include "scx/core/rng.h"
#include "scx/learning/network_predictor.h"

namespace scx::learning {
namespace {

constexpr char kStateMagic[] = "SCXTRAIN";
constexpr uint32_t kStateVersion = 1;

struct TargetBatch {
  torch::Tensor labels;   // (B, Z, Y, X) int64, 255 = ignore
  torch::Tensor weights;  // (B, Z, Y, X) float: position-aware, 0 on observed free space
};

TargetBatch makeTargets(const std::vector<const ScSample*>& batch, const core::ScVolumeOptions& volume) {
  const auto& d = volume.dims;
  const int64_t b = static_cast<int64_t>(batch.size()), n = static_cast<int64_t>(volume.voxelCount());
  TargetBatch t;
  t.labels = torch::empty({b, d.z(), d.y(), d.x()}, torch::kInt64);
  t.weights = torch::empty({b, d.z(), d.y(), d.x()});
  for (int64_t i = 0; i < b; ++i) {
    const ScSample& s = *batch[i];
    const std::vector<float> w = positionAwareWeights(s.target, d);
    int64_t* labels = t.labels[i].data_ptr<int64_t>();
    float* weights = t.weights[i].data_ptr<float>();
    for (int64_t v = 0; v < n; ++v) {
      labels[v] = s.target[v];
      weights[v] = s.view(v) == ViewClass::ObservedFree || s.target[v] == core::kIgnoreLabel ? 0.0f : w[v];
    }
  }
  return t;
}

}  // namespace

struct Trainer::Impl {
  ScNetwork& network;
  torch::optim::Adam optimizer;
  torch::Tensor class_weights;

  Impl(ScNetwork& net, const TrainerOptions& o)
      : network(net),
        optimizer(net.impl().module->parameters(),
                  torch::optim::AdamOptions(o.learning_rate).weight_decay(o.weight_decay)),
        class_weights(torch::ones({core::kNumClasses})) {
    class_weights[0] = kEmptyClassWeight;
  }

  torch::Tensor batchLoss(const std::vector<const ScSample*>& batch) {
    auto& net = network.impl();
    std::vector<NetworkInput> inputs;
    inputs.reserve(batch.size());
    for (const ScSample* s : batch) inputs.push_back(networkInputFor(s->frame, net));
    std::vector<const NetworkInput*> pointers;
    for (const auto& in : inputs) pointers.push_back(&in);
    const torch::Tensor logits = net.module->forward(makeInputBatch(pointers, net));
    const TargetBatch t = makeTargets(batch, net.conventions.volume);
    namespace F = torch::nn::functional;
    // Per voxel: class weight x negative log-likelihood (0 where ignored).
    const torch::Tensor ce = F::cross_entropy(
        logits, t.labels,
        F::CrossEntropyFuncOptions().weight(class_weights).ignore_index(core::kIgnoreLabel).reduction(torch::kNone));
    const torch::Tensor voxel_class_weight =
        class_weights.index({t.labels.clamp_max(core::kNumClasses - 1)}) * (t.labels != core::kIgnoreLabel);
    return (ce * t.weights).sum() / (voxel_class_weight * t.weights).sum().clamp_min(1e-6);
  }
};

Trainer::Trainer(ScNetwork& network, const TrainerOptions& options) {
  options.validate("trainer");
  impl_ = std::make_unique<Impl>(network, options);
}
Trainer::~Trainer() = default;

double Trainer::step(const std::vector<const ScSample*>& batch) {
  impl_->network.impl().module->train();
  impl_->optimizer.zero_grad();
  const torch::Tensor loss = impl_->batchLoss(batch);
  loss.backward();
  impl_->optimizer.step();
  return loss.item<double>();
}

double Trainer::loss(const std::vector<const ScSample*>& batch) {
  torch::NoGradGuard no_grad;
  impl_->network.impl().module->eval();
  return impl_->batchLoss(batch).item<double>();
}

void Trainer::setLearningRate(double learning_rate) {
  for (auto& group : impl_->optimizer.param_groups())
    static_cast<torch::optim::AdamOptions&>(group.options()).lr(learning_rate);
}

void Trainer::saveState(const std::string& path, int epochs_done) const {
  std::ostringstream archive;
  torch::serialize::OutputArchive torch_archive;
  impl_->optimizer.save(torch_archive);
  torch_archive.save_to(archive);
  const std::string bytes = archive.str();
  core::BinaryWriter out(kStateMagic, kStateVersion);
  out.write<int32_t>(epochs_done);
  out.writeVector(std::vector<uint8_t>(bytes.begin(), bytes.end()));
  out.save(path);
}

int Trainer::loadState(const std::string& path) {
  core::BinaryReader in(path, kStateMagic, kStateVersion);
  const int epochs = in.read<int32_t>();
  const auto bytes = in.readVector<uint8_t>();
  in.expectEnd();
  try {
    torch::serialize::InputArchive torch_archive;
    torch_archive.load_from(reinterpret_cast<const char*>(bytes.data()), bytes.size());
    impl_->optimizer.load(torch_archive);
  } catch (const c10::Error& e) {
    throw Error(path + ": the optimizer state does not fit the model");
  }
  return epochs;
}

const std::vector<std::string>& TrainOptions::lrSchedules() {
  static const std::vector<std::string> names{"constant", "cosine"};
  return names;
}

void TrainOptions::check(const std::string& path) const {
  core::require(!data.empty(), path + ".data", "is required");
  core::require(!val.empty(), path + ".val", "is required");
  core::require(!out.empty(), path + ".out", "is required");
}

double TrainOptions::learningRate(int epoch, size_t step, size_t steps) const {
  const double base = trainer.learning_rate;
  if (lr_schedule == "constant") return base;
  const double progress = (static_cast<double>(epoch) * static_cast<double>(steps) + static_cast<double>(step)) /
                          (static_cast<double>(epochs) * static_cast<double>(steps));
  return base * (lr_final_fraction + (1.0 - lr_final_fraction) * 0.5 * (1.0 + std::cos(M_PI * progress)));
}

std::vector<EpochReport> trainNetwork(const TrainOptions& o, const TrainCallbacks& cb) {
  o.validate("train");
  setTorchThreads(o.threads);
  const ScDataset train = loadDataset(o.data, o.max_train_samples);
  const ScDataset val = loadDataset(o.val, o.val_samples);
  if (train.volume.dims != val.volume.dims || train.volume.voxel_size != val.volume.voxel_size)
    throw Error(o.val + ": its volume differs from the training data's");
  const core::CameraIntrinsics intrinsics = train.samples.front().frame.intrinsics;
  if (cb.message)
    cb.message("training on " + std::to_string(train.samples.size()) + " samples, validating on " +
               std::to_string(val.samples.size()) + ", " + std::to_string(o.threads) + " threads");

  const std::string state_path = o.out + ".state";
  auto network = std::make_shared<ScNetwork>(
      o.resume ? ScNetwork::load(o.out)
               : ScNetwork(o.network, InputConventions{intrinsics, train.volume, o.depth_scale}));
  Trainer trainer(*network, o.trainer);
  int first_epoch = 0;
  if (o.resume) {
    first_epoch = trainer.loadState(state_path);
    if (cb.message) cb.message("resumed " + o.out + " after epoch " + std::to_string(first_epoch));
  }

  std::vector<size_t> order(train.samples.size());
  const size_t steps = (order.size() + o.batch - 1) / o.batch;
  std::vector<EpochReport> reports;
  for (int epoch = first_epoch; epoch < o.epochs; ++epoch) {
    const auto start = std::chrono::steady_clock::now();
    // The shuffle of an epoch depends on (seed, epoch) only, so a resumed run sees the same order.
    core::Rng rng(o.seed * 1000003ull + static_cast<uint64_t>(epoch));
    for (size_t i = 0; i < order.size(); ++i) order[i] = i;
    for (size_t i = order.size(); i > 1; --i)
      std::swap(order[i - 1], order[static_cast<size_t>(rng.uniformInt(0, static_cast<int>(i - 1)))]);
    EpochReport report;
    report.epoch = epoch + 1;
    double sum = 0.0;
    for (size_t s = 0; s < steps; ++s) {
      std::vector<const ScSample*> batch;
      for (size_t i = s * o.batch; i < std::min(order.size(), (s + 1) * o.batch); ++i)
        batch.push_back(&train.samples[order[i]]);
      trainer.setLearningRate(o.learningRate(epoch, s, steps));
      sum += trainer.step(batch);
      if (cb.step) cb.step(epoch + 1, s + 1, steps, sum / static_cast<double>(s + 1));
    }
    report.train_loss = sum / static_cast<double>(steps);

    double val_sum = 0.0;
    for (const auto& s : val.samples) val_sum += trainer.loss({&s});
    report.val_loss = val_sum / static_cast<double>(val.samples.size());
    NetworkPredictor predictor(network);
    report.val = evaluate(predictor, val);
    report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

    std::ostringstream note;
    note << "epochs " << report.epoch << ", train loss " << report.train_loss << ", val loss " << report.val_loss
         << ", val occluded IoU " << report.val.occluded.iou();
    network->setTrainingNote(note.str());
    network->save(o.out);
    trainer.saveState(state_path, report.epoch);
    reports.push_back(report);
    if (cb.epoch) cb.epoch(report);
  }
  return reports;
}

}  // namespace scx::learning
