#pragma once
// A service call that cannot hang its caller. roscpp's calls have no timeout, so a call to a
// process that is stopped (SIGSTOP, a hung robot) blocks forever. Here the call runs on a
// thread of its own with a fresh, non-persistent client; the caller waits at most `timeout_s`
// wall seconds and then goes on. A call left behind finishes (or stays blocked) on its own
// thread, touching nothing but the copies it holds.
#include <ros/ros.h>

#include <algorithm>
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

// A call on a persistent client to a server that may respawn (the environment's locks): a call
// that failed because the server went away is made again, on a new connection once the service
// is back, for up to `wait_s` wall seconds. The server must take a repeated call as the first
// (a lock granted again to its holder).
template <class Service>
bool callReconnecting(ros::NodeHandle nh, ros::ServiceClient& client, const std::string& name, Service& srv,
                      double wait_s) {
  const ros::WallTime until = ros::WallTime::now() + ros::WallDuration(wait_s);
  while (!(client.isValid() && client.call(srv))) {
    const double left_s = (until - ros::WallTime::now()).toSec();
    if (left_s <= 0.0 || !ros::ok()) return false;
    const int wait_ms = static_cast<int>(std::min(left_s, 1.0) * 1000.0) + 1;
    if (ros::service::waitForService(nh.resolveName(name), wait_ms)) client = nh.serviceClient<Service>(name, true);
  }
  return true;
}

}  // namespace glocal_ros
