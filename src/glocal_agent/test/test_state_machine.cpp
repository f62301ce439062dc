#include <gtest/gtest.h>

#include "glocal_agent/agent_state_machine.h"

using namespace glocal_agent;

TEST(AgentStateMachine, FollowsFigureOne) {
  AgentStateMachine m;
  EXPECT_EQ(m.mode(), Mode::Idle);
  m.tasksChanged(true);
  EXPECT_EQ(m.mode(), Mode::Execute);
  m.negotiationStarted();
  EXPECT_EQ(m.mode(), Mode::InteractExecute);
  EXPECT_TRUE(m.negotiating());
  m.tasksChanged(false);  // finished its last task while negotiating
  EXPECT_EQ(m.mode(), Mode::Interact);
  m.negotiationEnded();
  EXPECT_EQ(m.mode(), Mode::Idle);
  m.negotiationStarted();
  EXPECT_EQ(m.mode(), Mode::Interact);
  m.tasksChanged(true);  // won a task
  EXPECT_EQ(m.mode(), Mode::InteractExecute);
  m.negotiationEnded();
  EXPECT_EQ(m.mode(), Mode::Execute);
}

TEST(AgentStateMachine, BrokenIsFinal) {
  AgentStateMachine m;
  m.tasksChanged(true);
  m.broke();
  m.tasksChanged(true);
  m.negotiationStarted();
  m.negotiationEnded();
  EXPECT_EQ(m.mode(), Mode::Broken);
  EXPECT_STREQ(modeName(m.mode()), "broken");
}
