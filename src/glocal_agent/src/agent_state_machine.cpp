#include "glocal_agent/agent_state_machine.h"

namespace glocal_agent {

const char* modeName(Mode mode) {
  switch (mode) {
    case Mode::Idle: return "idle";
    case Mode::Interact: return "interact";
    case Mode::Execute: return "execute";
    case Mode::InteractExecute: return "interact & execute";
    case Mode::Broken: return "broken";
  }
  return "?";
}

void AgentStateMachine::tasksChanged(bool has_tasks) {
  switch (mode_) {
    case Mode::Idle:
    case Mode::Execute: mode_ = has_tasks ? Mode::Execute : Mode::Idle; break;
    case Mode::Interact:
    case Mode::InteractExecute: mode_ = has_tasks ? Mode::InteractExecute : Mode::Interact; break;
    case Mode::Broken: break;
  }
}

void AgentStateMachine::negotiationStarted() {
  if (mode_ == Mode::Idle) mode_ = Mode::Interact;
  else if (mode_ == Mode::Execute) mode_ = Mode::InteractExecute;
}

void AgentStateMachine::negotiationEnded() {
  if (mode_ == Mode::Interact) mode_ = Mode::Idle;
  else if (mode_ == Mode::InteractExecute) mode_ = Mode::Execute;
}

}  // namespace glocal_agent
