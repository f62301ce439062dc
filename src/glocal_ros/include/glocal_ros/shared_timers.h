#pragma once
// One steady timer per period for every node of a process (docs/scale.md, "Agents as nodelets").
// roscpp's TimerManager sorts its list of timers on every expiry, finding each one by a linear
// search: with the heartbeat timers of 1000 agents in one process, 58 % of it went there. A
// SharedTimers ticks once per period and posts each due member's callback onto the member's own
// callback queue, so that the member's threading is a timer's (its callbacks run where its other
// callbacks run) and a member whose queue is stuck (a hung agent) still misses its heartbeats.
// Firing times: glocal::SharedSchedule (about a period after the start, then once per tick).
#include <ros/callback_queue_interface.h>
#include <ros/ros.h>

#include <functional>
#include <memory>

namespace glocal_ros {

class SharedTimers {
  struct Shared;
  struct Member;

 public:
  // Its ticks run on `nh`'s callback queue (a node's spinner, or agents_node's main thread).
  explicit SharedTimers(ros::NodeHandle nh);

  // A member: its callback runs every period while it is started, and at most one firing of it
  // waits on its queue (one that fell behind gets one, as from a roscpp timer). Stopping it drops
  // a firing that was posted but has not run, also when it is started again before that came up;
  // destroying it also waits for one that is running (unless destroyed from inside it). On a
  // queue served by several threads, firings of one member never run at once. Move-only.
  class Timer {
   public:
    Timer() = default;
    Timer(Timer&&) noexcept = default;
    Timer& operator=(Timer&& other) noexcept;
    Timer(const Timer&) = delete;
    Timer& operator=(const Timer&) = delete;
    ~Timer();
    void start();
    void stop();

   private:
    friend class SharedTimers;
    void release();
    std::shared_ptr<Shared> shared_;
    std::shared_ptr<Member> member_;
  };

  // `fn` runs on `queue` every `period_s` (finite and > 0, else std::invalid_argument) while started.
  Timer every(double period_s, ros::CallbackQueueInterface* queue, std::function<void()> fn, bool started = true);

 private:
  std::shared_ptr<Shared> shared_;
};

}  // namespace glocal_ros
