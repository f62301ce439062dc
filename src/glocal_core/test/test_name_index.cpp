// Mission look-ups by name go through a cache (NameIndex); Mission stays plain data, so every
// edit of its vectors must still give the answer a linear scan gives, and threads sharing one
// Mission (the agents of a nodelet manager) must all get it while the first look-ups build it.
#include <gtest/gtest.h>

#include <string>
#include <thread>
#include <vector>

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

// Four threads look up names of a fresh Mission at once, each in its own order, so that they
// race to build the cache and then read it while others still build or miss; every answer must
// be the task's place in the vector (or -1 for a name that is not there). A fresh copy each
// round: a copy's cache starts empty, so every round races to build it again.
TEST(NameIndex, ThreadsSharingAMissionAllGetTheScansAnswer) {
  glocal::Mission original;
  constexpr int kTasks = 500, kThreads = 4, kRounds = 200;
  constexpr int kSteps[kThreads] = {1, 3, 7, 9};  // prime to kTasks
  for (int t = 0; t < kTasks; ++t) original.tasks.push_back({"task_" + std::to_string(t), {}, 0, 1.0});
  std::vector<int> wrong(kThreads, 0);
  for (int round = 0; round < kRounds; ++round) {
    const glocal::Mission m = original;
    std::vector<std::thread> threads;
    for (int k = 0; k < kThreads; ++k) {
      threads.emplace_back([&m, &wrong, &kSteps, k, round] {
        for (int i = 0; i < 50; ++i) {
          const int t = (i * kSteps[k] + k * 125 + round) % kTasks;  // a different order per thread
          wrong[k] += m.taskIndex("task_" + std::to_string(t)) != t;
          wrong[k] += m.taskIndex("absent_" + std::to_string(t)) != -1;
        }
      });
    }
    for (auto& thread : threads) thread.join();
  }
  for (int k = 0; k < kThreads; ++k) EXPECT_EQ(wrong[k], 0) << "thread " << k;
}

}  // namespace
