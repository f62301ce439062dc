// Mission look-ups by name go through a cache (NameIndex); Mission stays plain data, so every
// edit of its vectors must still give the answer a linear scan gives.
#include <gtest/gtest.h>

#include "glocal_core/mission.h"

namespace {

glocal::Mission threeTasks() {
  glocal::Mission m;
  m.agents = {{"a0", {}, 1}, {"a1", {}, 1}};
  m.tasks = {{"t0", {}, 0, 1.0}, {"t1", {}, 0, 1.0}, {"t2", {}, 0, 1.0}};
  return m;
}

TEST(NameIndex, FindsEveryNameAndNoOther) {
  const glocal::Mission m = threeTasks();
  EXPECT_EQ(m.taskIndex("t0"), 0);
  EXPECT_EQ(m.taskIndex("t2"), 2);
  EXPECT_EQ(m.taskIndex("t1"), 1);
  EXPECT_EQ(m.taskIndex("t3"), -1);
  EXPECT_EQ(m.taskIndex(""), -1);
  EXPECT_EQ(m.agentIndex("a1"), 1);
  EXPECT_EQ(m.agentIndex("t1"), -1);  // a task is no agent
}

TEST(NameIndex, FollowsEditsMadeAfterALookUp) {
  glocal::Mission m = threeTasks();
  ASSERT_EQ(m.taskIndex("t1"), 1);
  m.tasks[1].name = "renamed";  // in place: same vector, same size
  EXPECT_EQ(m.taskIndex("t1"), -1);
  EXPECT_EQ(m.taskIndex("renamed"), 1);
  m.tasks.erase(m.tasks.begin());  // every index shifts
  EXPECT_EQ(m.taskIndex("renamed"), 0);
  EXPECT_EQ(m.taskIndex("t2"), 1);
  EXPECT_EQ(m.taskIndex("t0"), -1);
  m.tasks.push_back({"t9", {}, 0, 1.0});
  EXPECT_EQ(m.taskIndex("t9"), 2);
}

TEST(NameIndex, ACopyAnswersForItsOwnVectors) {
  glocal::Mission m = threeTasks();
  ASSERT_EQ(m.taskIndex("t2"), 2);
  glocal::Mission copy = m;
  copy.tasks.erase(copy.tasks.begin());
  EXPECT_EQ(copy.taskIndex("t2"), 1);
  EXPECT_EQ(m.taskIndex("t2"), 2);
}

TEST(NameIndex, AnAssignedMissionAnswersForItsNewVectors) {
  glocal::Mission m = threeTasks();
  ASSERT_EQ(m.taskIndex("t1"), 1);
  glocal::Mission other = threeTasks();
  other.tasks[0].name = "u0";
  other.tasks[1].name = "u1";
  m = other;  // same sizes: the vectors may keep their buffers
  EXPECT_EQ(m.taskIndex("t1"), -1);
  EXPECT_EQ(m.taskIndex("u1"), 1);
  EXPECT_EQ(m.taskIndex("t2"), 2);
}

TEST(NameIndex, FirstOfADuplicateWinsAsInAScan) {
  glocal::Mission m = threeTasks();
  m.tasks[2].name = "t0";
  EXPECT_EQ(m.taskIndex("t0"), 0);
}

}  // namespace
