#pragma once
// A latched publisher that, on lossy links (system/message_loss > 0), also sends its last message
// again every period while `again()` says so: a subscriber whose copy was dropped gets it later.
// publish() may be called from any thread.
#include <ros/node_handle.h>
#include <ros/publisher.h>
#include <ros/timer.h>

#include <functional>
#include <mutex>
#include <optional>
#include <string>

namespace glocal_ros {

template <class M>
class RepeatingPublisher {
 public:
  // `period_s` <= 0: nothing is sent again.
  void advertise(ros::NodeHandle& nh, const std::string& topic, std::uint32_t queue, double period_s,
                 std::function<bool()> again) {
    pub_ = nh.advertise<M>(topic, queue, /*latch=*/true);
    if (period_s <= 0.0) return;
    repeating_ = true;
    timer_ = nh.createWallTimer(ros::WallDuration(period_s), [this, again](const ros::WallTimerEvent&) {
      std::lock_guard<std::mutex> lock(mutex_);
      if (last_ && again()) pub_.publish(*last_);
    });
  }
  void publish(const M& msg) {
    std::lock_guard<std::mutex> lock(mutex_);
    pub_.publish(msg);
    if (repeating_) last_ = msg;
  }
  std::uint32_t subscribers() const { return pub_.getNumSubscribers(); }

 private:
  ros::Publisher pub_;
  ros::WallTimer timer_;
  bool repeating_ = false;
  std::mutex mutex_;
  std::optional<M> last_;  // guarded by mutex_
};

}  // namespace glocal_ros
