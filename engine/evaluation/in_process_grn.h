// Components whose GRN controller is made in-process, the backend and the task still from the
// given components (the plugins): a replay and the turning analyses read the GRN's state
// (engine/view/replay_recorder.h), which the plugin ABI does not carry. The first-party
// plugins' GRN is the same code (tests/plugins/first_party_identity_test.cc).
#pragma once

#include <memory>

#include "engine/evaluation/components.h"

namespace animat {

class InProcessGrn final : public Components {
 public:
  explicit InProcessGrn(const Components& c) : c_(c) {}
  std::unique_ptr<const Parts> parts(const Experiment& e) const override;

 private:
  const Components& c_;
};

}  // namespace animat
