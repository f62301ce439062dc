#include "glocal_agent/reply_collector.h"

#include <algorithm>
#include <chrono>

namespace glocal_agent {

std::uint64_t ReplyCollector::open(std::uint32_t tag, std::size_t expected) {
  std::lock_guard<std::mutex> lock(mutex_);
  open_ = (static_cast<std::uint64_t>(tag) << 32) | (++counter_ & 0xffffffffu);
  expected_ = expected;
  replies_.clear();
  return open_;
}

bool ReplyCollector::add(std::uint64_t id, Reply reply) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (open_ == 0 || id != open_) return false;  // a late reply to a closed request
    // A re-sent request is answered again: one reply per responder, the latest.
    for (Reply& r : replies_) {
      if (r.agent == reply.agent) {
        r = std::move(reply);
        return true;
      }
    }
    replies_.push_back(std::move(reply));
  }
  cv_.notify_all();
  return true;
}

ReplyCollector::Outcome ReplyCollector::wait(ReplyPolicy policy, double timeout_s, const std::function<void()>& resend,
                                             double resend_s) {
  using Clock = std::chrono::steady_clock;
  std::unique_lock<std::mutex> lock(mutex_);
  Outcome out;
  auto ready = [&] { return stopping_ || enoughReplies(policy, replies_.size(), expected_); };
  const auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(timeout_s));
  const auto period = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(resend_s));
  for (;;) {
    const bool resending = resend && resend_s > 0;
    const auto until = resending ? std::min(deadline, Clock::now() + period) : deadline;
    if (cv_.wait_until(lock, until, ready)) {
      out.complete = true;
      break;
    }
    if (Clock::now() >= deadline) break;
    lock.unlock();
    resend();  // the request or some replies were lost: ask again
    ++out.resends;
    lock.lock();
  }
  if (stopping_) out.complete = false;
  out.replies = std::move(replies_);
  replies_.clear();
  open_ = 0;
  return out;
}

void ReplyCollector::stop() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  cv_.notify_all();
}

bool ReplyCollector::stopped() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return stopping_;
}

}  // namespace glocal_agent
