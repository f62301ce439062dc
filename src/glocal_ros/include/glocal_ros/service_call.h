#pragma once
// A service call that cannot hang its caller. roscpp's calls have no timeout, so a call to a
// process that is stopped (SIGSTOP, a hung robot) blocks forever. Here the call runs on a
// thread of its own with a fresh, non-persistent client; the caller waits at most `timeout_s`
// wall seconds and then goes on. A call left behind finishes (or stays blocked) on its own
// thread, touching nothing but the copies it holds.
#include <ros/ros.h>

#include <chrono>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

namespace glocal_ros {

enum class CallResult { Ok, Failed, TimedOut };

template <class Service>
CallResult callWithTimeout(ros::NodeHandle nh, const std::string& name, Service& srv, double timeout_s) {
  struct Shared {
    std::mutex mutex;
    std::condition_variable cv;
    bool done = false;
    bool ok = false;
    Service srv;
  };
  auto shared = std::make_shared<Shared>();
  shared->srv = srv;
  std::thread([nh, name, shared]() mutable {
    ros::ServiceClient client = nh.serviceClient<Service>(name);
    Service copy;
    {
      std::lock_guard<std::mutex> lock(shared->mutex);
      copy = shared->srv;
    }
    const bool ok = client.call(copy);
    std::lock_guard<std::mutex> lock(shared->mutex);
    shared->srv = copy;
    shared->ok = ok;
    shared->done = true;
    shared->cv.notify_all();
  }).detach();
  std::unique_lock<std::mutex> lock(shared->mutex);
  if (!shared->cv.wait_for(lock, std::chrono::duration<double>(timeout_s), [&] { return shared->done; })) {
    return CallResult::TimedOut;
  }
  if (!shared->ok) return CallResult::Failed;
  srv = shared->srv;
  return CallResult::Ok;
}

}  // namespace glocal_ros
