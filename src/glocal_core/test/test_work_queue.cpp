// WorkQueue: jobs run in order on another thread; stop drops what has not started.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <future>
#include <thread>
#include <vector>

#include "glocal_core/work_queue.h"

TEST(WorkQueue, JobsRunInOrderOnTheWorker) {
  std::vector<int> done;
  std::thread::id worker;
  std::promise<void> third;
  {
    glocal::WorkQueue<int> q([&](int& job) {
      worker = std::this_thread::get_id();
      done.push_back(job);
      if (job == 3) third.set_value();
    });
    q.push(1);
    q.push(2);
    q.push(3);
    ASSERT_EQ(third.get_future().wait_for(std::chrono::seconds(10)), std::future_status::ready);
  }
  EXPECT_EQ(done, (std::vector<int>{1, 2, 3}));
  EXPECT_NE(worker, std::this_thread::get_id());
}

TEST(WorkQueue, NoJobStartsOnceStopIsRequested) {
  std::vector<int> done;
  std::promise<void> first;
  glocal::WorkQueue<int>* queue = nullptr;
  glocal::WorkQueue<int> q([&](int& job) {
    done.push_back(job);
    if (job == 1) {
      queue->requestStop();  // from the worker, while 2 and 3 wait
      first.set_value();
    }
  });
  queue = &q;
  q.push(1);
  q.push(2);
  q.push(3);
  ASSERT_EQ(first.get_future().wait_for(std::chrono::seconds(10)), std::future_status::ready);
  q.stop();
  EXPECT_EQ(done, std::vector<int>{1});
}
