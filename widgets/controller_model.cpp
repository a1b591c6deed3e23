#include "widgets/controller_model.hpp"

#include "widgets/link_labels.hpp"

#include <QUndoCommand>
#include <algorithm>

namespace walklab::widgets {
namespace {

// One undo step: the controller before and after. Consecutive weight edits of one cell merge.
class ControllerEdit : public QUndoCommand {
 public:
  /// `merge_key` names the cell a weight edit changes (-1: not a weight edit); `joins` lets this
  /// edit merge into the previous edit of the same cell.
  ControllerEdit(ControllerModel* model, control::Controller before, control::Controller after,
                 const QString& label, int merge_key, bool joins, bool replaces = false)
      : QUndoCommand(label),
        model_(model),
        before_(std::move(before)),
        after_(std::move(after)),
        merge_key_(merge_key),
        joins_(joins),
        replaces_(replaces) {}

  void redo() override { model_->apply(after_, replaces_); }
  void undo() override { model_->apply(before_, replaces_); }
  int id() const override { return merge_key_ >= 0 ? 1 : -1; }
  bool mergeWith(const QUndoCommand* other) override {
    const auto* o = static_cast<const ControllerEdit*>(other);
    if (!o->joins_ || o->merge_key_ != merge_key_) return false;
    after_ = o->after_;
    return true;
  }

 private:
  ControllerModel* model_;
  control::Controller before_, after_;
  int merge_key_;
  bool joins_;
  bool replaces_;  ///< one walker for another (ControllerModel::replace), done, undone or redone
};

// As the matrix and the diagram name a link: "upper body ← φk,st".
QString link_name(const control::Controller& c, int network, int input) {
  return readable_name(c.network_names[network]) + QStringLiteral(" ← ") + input_symbol(c.input_names[input]);
}

}  // namespace

ControllerModel::ControllerModel(QObject* parent) : QObject(parent) {}

void ControllerModel::push(control::Controller after, const QString& label, int merge_key,
                           bool joins, bool replaces) {
  undo_.push(new ControllerEdit(this, controller_, std::move(after), label, merge_key, joins, replaces));
  emit pushed();
}

void ControllerModel::set_weight(int network, int input, double value, bool merge,
                                 bool initiation) {
  control::Controller after = controller_;
  (initiation ? after.networks[network].init : after.networks[network].walk)[input] = value;
  const int key = network * control::kMaxInputs + input;
  push(std::move(after),
       (initiation ? tr("initiation weight %1") : tr("weight %1"))
           .arg(link_name(controller_, network, input)),
       initiation ? control::kMaxNetworks * control::kMaxInputs + key : key, merge);
}

bool ControllerModel::set_link(int network, int input, bool connected) {
  if (!controller_.prunable(network, input)) return false;
  if (controller_.networks[network].mask[input] == connected) return true;
  control::Controller after = controller_;
  control::Network& n = after.networks[network];
  n.mask[input] = connected;
  // A link pruned with its weight gone (the paper's pruning zeroes it) comes back, while a
  // walker that keeps it is compared with, with that walker's weights: at 0 it did nothing,
  // though the tooltip gave the other's (a SIL's link restored from the FIL it came from).
  const control::Controller* other = comparison();
  const bool from_other = connected && n.walk[input] == 0.0 && n.init[input] == 0.0 && other &&
                          other->networks[network].mask[input];
  if (from_other) {
    n.walk[input] = other->networks[network].walk[input];
    n.init[input] = other->networks[network].init[input];
  }
  const QString name = link_name(controller_, network, input);
  push(std::move(after),
       from_other  ? tr("restore %1 with %2's weight").arg(name, comparison_name_)
       : connected ? tr("restore %1").arg(name)
                   : tr("prune %1").arg(name),
       -1, false);
  return true;
}

bool ControllerModel::toggle_link(int network, int input) {
  return set_link(network, input, !controller_.networks[network].mask[input]);
}

namespace {
QString pd_label(const control::Controller& c, int network, bool initiation) {
  const QString name = readable_name(c.network_names[network]);
  if (!initiation) return ControllerModel::tr("PD gains of %1").arg(name);
  // In angle mode kp and kd are the network's own, shared by both weight sets.
  return c.output == control::OutputMode::kAngle ? ControllerModel::tr("PD gains of %1 (W_init's set point)").arg(name)
                                                 : ControllerModel::tr("initiation PD gains of %1").arg(name);
}
}  // namespace

void ControllerModel::edit_pd(int network, const std::function<void(control::biped2d_inputs::PdGains&)>& edit,
                              bool initiation, int merge_key, bool joins) {
  namespace inputs = control::biped2d_inputs;
  control::Controller after = controller_;
  control::Network& n = after.networks[network];
  const int bias = after.bias_input();
  // A walker without a gait initiation never uses W_init: there both sets move, each by the edit.
  const bool both = after.t_init <= 0.0;
  const bool walk_too = !initiation || both, init_too = initiation || both;
  if (after.output == control::OutputMode::kAngle) {
    inputs::PdGains g{n.kp, n.kd, (initiation ? n.init : n.walk)[bias]};
    edit(g);
    n.kp = g.kp;
    n.kd = g.kd;
    if (walk_too) {
      inputs::PdGains w{0, 0, n.walk[bias]};
      edit(w);
      n.walk[bias] = w.set_point;
    }
    if (init_too) {
      inputs::PdGains i{0, 0, n.init[bias]};
      edit(i);
      n.init[bias] = i.set_point;
    }
  } else {
    for (const bool walk : {true, false}) {
      if (walk ? !walk_too : !init_too) continue;
      inputs::PdGains g = inputs::pd_gains(after, network, walk);
      const double kp_before = g.kp;
      edit(g);
      inputs::set_pd_weights(after, network, g, walk);
      if (walk && g.kp != kp_before && g.kp > 0.0) after.mutation_scale[network] = g.kp;
    }
  }
  push(std::move(after), pd_label(controller_, network, initiation), merge_key, joins);
}

void ControllerModel::set_comparison(const control::Controller& other, const QString& name) {
  comparison_ = other;
  comparison_name_ = name;
  emit comparison_changed();
}

void ControllerModel::clear_comparison() {
  comparison_.reset();
  comparison_name_.clear();
  emit comparison_changed();
}

const control::Controller* ControllerModel::comparison() const {
  if (!comparison_ || !control::why_not_comparable(controller_, *comparison_).empty()) return nullptr;
  return &*comparison_;
}

void ControllerModel::set_t_init(double seconds, bool wheel) {
  if (seconds == controller_.t_init) return;
  control::Controller after = controller_;
  after.t_init = std::clamp(seconds, 0.0, 2.0);
  constexpr int kTInitKey = (1 << 16) - 1;  // below the PD tuner's keys, above every cell's
  // Joins the previous step only if both are wheel notches under a second apart and nothing
  // has moved the history since (an undo, another edit): a wheel turn, not two typed values.
  const bool joins = wheel && t_init_edit_index_ == undo_.index() && t_init_clock_.isValid() &&
                     t_init_clock_.elapsed() < 1000;
  push(std::move(after), tr("t_init %1 s").arg(after.t_init, 0, 'f', 2), kTInitKey, joins);
  t_init_edit_index_ = wheel ? undo_.index() : -1;
  t_init_clock_.start();
}

void ControllerModel::replace(const control::Controller& controller, const QString& label) {
  push(controller, label, -1, false, /*replaces=*/true);
}

void ControllerModel::reset(const control::Controller& controller) {
  controller_ = controller;
  undo_.clear();
  emit changed();
}

void ControllerModel::set_identity(const std::string& name, const control::Provenance& provenance) {
  controller_.name = name;
  controller_.provenance = provenance;
  emit changed();
}

void ControllerModel::apply(const control::Controller& controller, bool replaced) {
  controller_ = controller;
  emit changed();
  emit edited(controller_);
  if (replaced) emit walker_replaced();
}

}  // namespace walklab::widgets
