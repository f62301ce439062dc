#pragma once
// A callback queue served by a thread of its own: what must not wait behind the main spinner's
// callbacks (a watchdog, liveness checks) is created on handle(). Declare it before the timers,
// subscriptions and publishers made on it: they go first, then the queue.
#include <ros/callback_queue.h>
#include <ros/node_handle.h>
#include <ros/spinner.h>

#include <memory>

namespace glocal_ros {

class OwnQueue {
 public:
  OwnQueue() = default;
  OwnQueue(const OwnQueue&) = delete;
  OwnQueue& operator=(const OwnQueue&) = delete;
  ~OwnQueue() {
    stop();
    queue_.clear();
  }
  ros::NodeHandle handle(const ros::NodeHandle& nh) {
    ros::NodeHandle on_queue(nh);
    on_queue.setCallbackQueue(&queue_);
    return on_queue;
  }
  void start() {
    spinner_ = std::make_unique<ros::AsyncSpinner>(1, &queue_);
    spinner_->start();
  }
  // Its thread ends: no callback of the queue runs from now on.
  void stop() {
    if (spinner_) spinner_->stop();
  }

 private:
  ros::CallbackQueue queue_;
  std::unique_ptr<ros::AsyncSpinner> spinner_;
};

}  // namespace glocal_ros
