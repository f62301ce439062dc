#pragma once
// One worker thread and its queue: jobs pushed from any thread run one at a time, in order, on the
// worker (the environment's failure notices, an agent's negotiations), so the thread that pushes
// them — a single-threaded ROS spinner — never blocks on them.
#include <condition_variable>
#include <deque>
#include <functional>
#include <mutex>
#include <thread>
#include <utility>

namespace glocal {

template <typename Job>
class WorkQueue {
 public:
  explicit WorkQueue(std::function<void(Job&)> work) : work_(std::move(work)), thread_([this] { loop(); }) {}
  ~WorkQueue() { stop(); }
  WorkQueue(const WorkQueue&) = delete;
  WorkQueue& operator=(const WorkQueue&) = delete;

  void push(Job job) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      jobs_.push_back(std::move(job));
    }
    cv_.notify_one();
  }
  // From now on no job starts (those queued are dropped); safe on the worker itself.
  void requestStop() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      stopping_ = true;
    }
    cv_.notify_all();
  }
  // requestStop, then wait for the job running (unblock it first). Not on the worker.
  void stop() {
    requestStop();
    if (thread_.joinable()) thread_.join();
  }

 private:
  void loop() {
    for (;;) {
      Job job;
      {
        std::unique_lock<std::mutex> lock(mutex_);
        cv_.wait(lock, [&] { return stopping_ || !jobs_.empty(); });
        if (stopping_) return;
        job = std::move(jobs_.front());
        jobs_.pop_front();
      }
      work_(job);
    }
  }

  std::function<void(Job&)> work_;
  std::mutex mutex_;
  std::condition_variable cv_;
  std::deque<Job> jobs_;
  bool stopping_ = false;  // guarded by mutex_
  std::thread thread_;     // last: started once everything above exists
};

}  // namespace glocal
