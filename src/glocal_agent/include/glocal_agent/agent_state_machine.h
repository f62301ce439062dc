#pragma once
// The agent's four-state machine of the paper (section IV.A, Fig. 1), plus the terminal broken
// state: idle <-> execute when tasks arrive or run out; either enters its interact variant when a
// negotiation starts and returns to where it was when the negotiation ends.
#include <cstdint>

namespace glocal_agent {

enum class Mode : std::uint8_t { Idle = 0, Interact = 1, Execute = 2, InteractExecute = 3, Broken = 4 };

const char* modeName(Mode mode);

class AgentStateMachine {
 public:
  Mode mode() const { return mode_; }
  bool negotiating() const { return mode_ == Mode::Interact || mode_ == Mode::InteractExecute; }

  // The agent's task list became non-empty / empty.
  void tasksChanged(bool has_tasks);
  void negotiationStarted();
  void negotiationEnded();
  void broke() { mode_ = Mode::Broken; }

 private:
  Mode mode_ = Mode::Idle;
};

}  // namespace glocal_agent
