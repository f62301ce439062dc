#include "glocal_ros/shared_timers.h"

#include <ros/callback_queue_interface.h>

#include <atomic>
#include <boost/make_shared.hpp>
#include <cstdint>
#include <map>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "glocal_core/shared_schedule.h"

namespace glocal_ros {

struct SharedTimers::Member {
  double period_s;
  ros::CallbackQueueInterface* queue;
  std::function<void()> fn;
  std::atomic<bool> started;
  // Held while its callback runs: release() takes it to wait for a running firing (roscpp's
  // removeByID does not), unless it is called from inside that firing (`calling`).
  std::mutex running;
  std::atomic<std::thread::id> calling{};
  // The owner id of its posted firings on `queue`: its address, unique while it lives (roscpp
  // uses its own objects' addresses the same way).
  std::uint64_t id() const { return reinterpret_cast<std::uint64_t>(this); }
};

namespace {
double steadyNow() { return ros::SteadyTime::now().toSec(); }
}  // namespace

struct SharedTimers::Shared {
  // One posted firing: the member's callback, unless the member was stopped since.
  class Firing : public ros::CallbackInterface {
   public:
    explicit Firing(std::shared_ptr<Member> member) : member_(std::move(member)) {}
    CallResult call() override {
      std::lock_guard<std::mutex> lock(member_->running);
      if (!member_->started.load()) return Success;
      member_->calling = std::this_thread::get_id();
      member_->fn();
      member_->calling = std::thread::id();
      return Success;
    }

   private:
    std::shared_ptr<Member> member_;
  };

  ros::NodeHandle nh;
  std::mutex mutex;
  struct Group {
    ros::WallTimer timer;
    glocal::SharedSchedule schedule;
    std::map<std::uint64_t, std::shared_ptr<Member>> members;
  };
  std::map<double, Group> groups;  // by period

  void tick(double period_s) {
    std::lock_guard<std::mutex> lock(mutex);
    Group& g = groups.at(period_s);
    for (std::uint64_t id : g.schedule.due(steadyNow())) {
      const std::shared_ptr<Member>& m = g.members.at(id);
      m->queue->addCallback(boost::make_shared<Firing>(m), id);
    }
  }
};

SharedTimers::SharedTimers(ros::NodeHandle nh) : shared_(std::make_shared<Shared>()) { shared_->nh = nh; }

SharedTimers::Timer SharedTimers::every(double period_s, ros::CallbackQueueInterface* queue, std::function<void()> fn,
                                        bool started) {
  if (!(period_s > 0.0))
    throw std::invalid_argument("shared timer: period " + std::to_string(period_s) + " s must be > 0");
  auto member = std::make_shared<Member>();
  member->period_s = period_s;
  member->queue = queue;
  member->fn = std::move(fn);
  member->started = started;
  {
    std::lock_guard<std::mutex> lock(shared_->mutex);
    auto [it, made] = shared_->groups.try_emplace(period_s);
    if (made) {
      std::weak_ptr<Shared> weak = shared_;
      it->second.timer = shared_->nh.createWallTimer(ros::WallDuration(period_s), [weak, period_s](const auto&) {
        if (auto s = weak.lock()) s->tick(period_s);
      });
    }
    it->second.schedule.add(member->id(), period_s, steadyNow(), started);
    it->second.members[member->id()] = member;
  }
  Timer t;
  t.shared_ = shared_;
  t.member_ = std::move(member);
  return t;
}

void SharedTimers::Timer::start() {
  if (!member_) return;
  std::lock_guard<std::mutex> lock(shared_->mutex);
  shared_->groups.at(member_->period_s).schedule.start(member_->id(), steadyNow());
  member_->started = true;
}

void SharedTimers::Timer::stop() {
  if (!member_) return;
  std::lock_guard<std::mutex> lock(shared_->mutex);
  shared_->groups.at(member_->period_s).schedule.stop(member_->id());
  member_->started = false;  // a firing already posted checks it
}

void SharedTimers::Timer::release() {
  if (!member_) return;
  {
    std::lock_guard<std::mutex> lock(shared_->mutex);
    auto& g = shared_->groups.at(member_->period_s);
    g.schedule.remove(member_->id());
    g.members.erase(member_->id());
    member_->started = false;
  }
  // Outside the lock: a firing that is running may itself start or stop timers.
  member_->queue->removeByID(member_->id());  // the firings not yet run
  if (member_->calling.load() != std::this_thread::get_id()) {
    std::lock_guard<std::mutex> wait(member_->running);  // the one running, if any
  }
  member_.reset();
  shared_.reset();
}

SharedTimers::Timer& SharedTimers::Timer::operator=(Timer&& other) noexcept {
  if (this != &other) {
    release();
    shared_ = std::move(other.shared_);
    member_ = std::move(other.member_);
  }
  return *this;
}

SharedTimers::Timer::~Timer() { release(); }

}  // namespace glocal_ros
