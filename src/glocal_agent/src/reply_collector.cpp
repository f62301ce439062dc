#include "glocal_agent/reply_collector.h"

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
    replies_.push_back(std::move(reply));
  }
  cv_.notify_all();
  return true;
}

ReplyCollector::Outcome ReplyCollector::wait(ReplyPolicy policy, double timeout_s) {
  std::unique_lock<std::mutex> lock(mutex_);
  Outcome out;
  out.complete = cv_.wait_for(lock, std::chrono::duration<double>(timeout_s), [&] {
    return stopping_ || enoughReplies(policy, replies_.size(), expected_);
  });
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
