#include "core/sim/stepper.hpp"

namespace mm {

Stepper::Stepper(const RunSpec& spec, StepHook* hook, bool early_stop)
    : run_(spec), hook_(hook), early_stop_(early_stop) {
  start();
}

void Stepper::start() {
  monitor_.emplace(run_);
  monitor_->observe(run_);
  settled_ = false;
  if (early_stop_) settle_.emplace(run_);
}

void Stepper::step() {
  run_.step();
  if (hook_) hook_->after_step(run_);
  monitor_->observe(run_);
  if (settle_) settled_ = settle_->observe(run_);
}

void Stepper::reset() {
  run_.reset();
  if (hook_) hook_->after_reset(run_);
  start();
}

RunSummary Stepper::summary() const {
  RunSummary s = monitor_->summary();
  if (hook_) hook_->add_results(s);
  return s;
}

}  // namespace mm
