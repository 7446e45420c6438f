#include "nbv_strategy.h"

#include <ompl/base/PlannerTerminationCondition.h>

#include "nbv_tree_search.h"
#include "scx/core/error.h"
#include "scx/planners/exploration_planner.h"

namespace scx::planners {
namespace {

class NbvStrategy final : public ExplorationStrategy {
 public:
  explicit NbvStrategy(const StrategyContext& c)
      : kind_(c.options.kind),
        planner_(std::make_shared<NbvTreeSearch>(c.si, c.checker, c.kind_options.as<NbvTreeOptions>(), c.gain,
                                                 c.options.limits, c.rng, c.section)) {
    planner_->setup();
  }

  void start(const dynamics::Waypoint& root) override { planner_->reset(root); }

  void spend(int budget) override {
    const size_t until = planner_->attempts() + static_cast<size_t>(budget);
    planner_->solve(ompl::base::PlannerTerminationCondition([&] { return planner_->attempts() >= until; }));
  }

  size_t spent() const override { return planner_->attempts(); }

  // The tree re-evaluates the nodes near the robot when it chooses (next): nothing to do here.
  void mapChanged(const Eigen::Vector3d&, double) override {}

  std::optional<PlannerTarget> next(const dynamics::TrajectoryPoint& from) override {
    const dynamics::Waypoint at{from.position, from.yaw};
    const bool moving = from.velocity.norm() > 0.0;
    planner_->refresh(from.position);  // resets segment costs to rest-to-rest: before rootAt's
    if (moving) planner_->rootAt(from);
    PlannerTarget target{{at}, 0.0, 0.0, 0.0};
    chosen_ = -1;
    for (int k = 0; k < planner_->options().path_segments; ++k) {
      const int best = planner_->advanceRoot();
      if (best == -1) break;
      const TreeNode& n = planner_->tree().node(best);
      if (k == 0) {
        target.utility = n.utility;
        target.gain = n.gain;
      }
      const dynamics::Waypoint reached{n.position, n.yaw};
      target.cost +=
          k == 0 && moving ? planner_->segmentCost(from, reached) : planner_->segmentCost(target.path.back(), reached);
      target.path.push_back(reached);
      chosen_ = best;
    }
    if (chosen_ == -1) return std::nullopt;
    return target;
  }

  // The tree as it is, rooted at the last chosen node.
  PlanningData data() const override {
    PlanningData d = treeData();
    d.chosen = chosen_;
    return d;
  }

  std::map<std::string, std::string> parameters() const override {
    std::map<std::string, std::string> out;
    planner_->params().getParams(out);
    return out;
  }

  // Through OMPL's parameter set, whose setters refuse a value without changing anything.
  void setParameter(const std::string& name, const std::string& value) override {
    if (!planner_->params().hasParam(name)) throw Error(planner_->section() + "." + name + ": unknown key");
    planner_->params().setParam(name, value);
  }

 private:
  PlanningData treeData() const {
    PlanningData d;
    d.kind = kind_;
    const NbvTree& tree = planner_->tree();
    for (int id : tree.ids()) {
      const TreeNode& n = tree.node(id);
      d.candidates.push_back(
          {id, id == tree.root() ? -1 : n.parent, -1, n.position, n.yaw, n.gain, n.path_cost, n.utility});
    }
    return d;
  }

  std::string kind_;
  std::shared_ptr<NbvTreeSearch> planner_;
  int chosen_ = -1;
};

}  // namespace

std::unique_ptr<ExplorationStrategy> makeNbvStrategy(const StrategyContext& context) {
  return std::make_unique<NbvStrategy>(context);
}

}  // namespace scx::planners
