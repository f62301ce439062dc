#pragma once
// The replies to one help request (paper section IV.C), collected on the thread that receives
// them and awaited by the negotiator's thread. ROS-free, thread-safe: add() and stop() may be
// called from any thread while wait() blocks.
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <vector>

#include "glocal_agent/willingness.h"

namespace glocal_agent {

class ReplyCollector {
 public:
  struct Outcome {
    std::vector<Reply> replies;  // in arrival order
    bool complete = false;       // the policy was satisfied (false: t_w passed, or stop())
    int resends = 0;             // times `resend` was called
  };

  // Opens a new request expecting `expected` replies and returns its id; replies to any
  // earlier request are dropped from then on. `tag` keeps ids of different agents apart.
  std::uint64_t open(std::uint32_t tag, std::size_t expected);
  // A reply to request `id`; false (and ignored) when that request is not the open one. A second
  // reply of the same responder (to a re-sent request) replaces its first.
  bool add(std::uint64_t id, Reply reply);
  // Blocks until the policy is satisfied, `timeout_s` (t_w, wall seconds) passes or stop() is
  // called, then closes the request. With `resend` and resend_s > 0, calls resend() (on this
  // thread, no lock held) every resend_s while waiting: the request may have been lost.
  Outcome wait(ReplyPolicy policy, double timeout_s, const std::function<void()>& resend = {}, double resend_s = 0);
  // Wakes every wait() and makes later ones return at once (the node is shutting down).
  void stop();
  bool stopped() const;

 private:
  mutable std::mutex mutex_;
  std::condition_variable cv_;
  std::uint64_t open_ = 0;  // 0: no request open
  std::uint64_t counter_ = 0;
  std::size_t expected_ = 0;
  std::vector<Reply> replies_;
  bool stopping_ = false;
};

}  // namespace glocal_agent
