#include "glocal_ros/shared_timers.h"

#include <ros/callback_queue_interface.h>

#include <atomic>
#include <boost/make_shared.hpp>
#include <cstdint>
#include <map>
#include <mutex>
#include <thread>
#include <utility>
#include <vector>

#include "glocal_core/shared_schedule.h"

namespace glocal_ros {

struct SharedTimers::Member {
  double period_s;
  ros::CallbackQueueInterface* queue;
  std::function<void()> fn;
  // Every stop() begins a new generation: a firing posted before it does not run, even when the
  // member was started again before the firing came up (roscpp's stop() removes it likewise).
  std::atomic<std::uint64_t> generation{0};
  // At most one firing waits on the queue, as with a roscpp timer (it schedules its next expiry
  // once a callback has run): a queue that fell behind gets one firing, not one per period missed.
  std::atomic<bool> posted{false};
  // Held while its callback runs: release() takes it to wait for a running firing (roscpp's
  // removeByID returned while one ran, in a test here), unless called from inside that firing.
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
  // One posted firing: the member's callback, unless the member was stopped (or destroyed) since.
  class Firing : public ros::CallbackInterface {
   public:
    Firing(std::shared_ptr<Member> member, std::uint64_t generation)
        : member_(std::move(member)), generation_(generation) {}
    CallResult call() override {
      member_->posted = false;
      // try_lock: on a queue served by several threads a second firing never waits on the first.
      std::unique_lock<std::mutex> lock(member_->running, std::try_to_lock);
      if (!lock.owns_lock() || member_->generation.load() != generation_) return Success;  // stopped since
      struct Calling {
        Member& m;
        explicit Calling(Member& member) : m(member) { m.calling = std::this_thread::get_id(); }
        ~Calling() { m.calling = std::thread::id(); }
      } calling(*member_);
      member_->fn();
      return Success;
    }

   private:
    std::shared_ptr<Member> member_;
    std::uint64_t generation_;
  };

  ros::NodeHandle nh;
  std::mutex mutex;
  // A group's roscpp timer ticks only while one of its members is started: an idle one (the
  // readiness check, once ready) would wake the process every period for nothing. Its own tick
  // stops it; start() and every() start it again. Both take `control` first, then `mutex`, and
  // neither holds `mutex` while it waits for `control`.
  std::mutex control;
  struct Group {
    ros::SteadyTimer timer;  // made under `mutex`, started under `control`
    bool ticking = false;    // under `mutex`
    glocal::SharedSchedule schedule;
    std::map<std::uint64_t, std::shared_ptr<Member>> members;
    // A member started (under `mutex`): whether the timer may be idle and must be woken up.
    bool markTicking() { return !std::exchange(ticking, true); }
  };
  std::map<double, Group> groups;  // by period

  // After markTicking() said so, outside `mutex`.
  void wakeUp(Group& g) {
    std::lock_guard<std::mutex> c(control);
    g.timer.start();  // nothing when it ticks
  }

  // `expected`: the tick's scheduled time, on the steady clock of the members' start times. Due
  // times are compared with it, not with the tick's late-by-some-ms run time, so a member fires
  // at every tick of its period, never skipping one for the latency of another.
  void tick(double period_s, double expected) {
    Group* g = nullptr;
    {
      std::lock_guard<std::mutex> lock(mutex);
      g = &groups.at(period_s);
      for (std::uint64_t id : g->schedule.due(expected)) {
        const std::shared_ptr<Member>& m = g->members.at(id);
        if (!m->posted.exchange(true)) m->queue->addCallback(boost::make_shared<Firing>(m, m->generation.load()), id);
      }
      if (g->schedule.anyStarted()) return;
      g->ticking = false;
    }
    std::lock_guard<std::mutex> c(control);
    std::lock_guard<std::mutex> lock(mutex);
    if (!g->ticking) g->timer.stop();  // no member started it again meanwhile
  }
};

SharedTimers::SharedTimers(ros::NodeHandle nh) : shared_(std::make_shared<Shared>()) { shared_->nh = nh; }

SharedTimers::Timer SharedTimers::every(double period_s, ros::CallbackQueueInterface* queue, std::function<void()> fn,
                                        bool started) {
  glocal::SharedSchedule::checkPeriod(period_s);  // before a roscpp timer is made with it
  auto member = std::make_shared<Member>();
  member->period_s = period_s;
  member->queue = queue;
  member->fn = std::move(fn);
  Shared::Group* g = nullptr;
  bool wake = false;
  {
    std::lock_guard<std::mutex> lock(shared_->mutex);
    auto [it, made] = shared_->groups.try_emplace(period_s);
    g = &it->second;
    if (made) {
      std::weak_ptr<Shared> weak = shared_;
      g->timer = shared_->nh.createSteadyTimer(
          ros::WallDuration(period_s),
          [weak, period_s](const ros::SteadyTimerEvent& e) {
            if (auto s = weak.lock()) s->tick(period_s, e.current_expected.toSec());
          },
          /*oneshot=*/false, /*autostart=*/false);
    }
    g->schedule.add(member->id(), period_s, steadyNow(), started);
    g->members[member->id()] = member;
    wake = started && g->markTicking();
  }
  if (wake) shared_->wakeUp(*g);
  Timer t;
  t.shared_ = shared_;
  t.member_ = std::move(member);
  return t;
}

void SharedTimers::Timer::start() {
  if (!member_) return;
  Shared::Group* g = nullptr;
  bool wake = false;
  {
    std::lock_guard<std::mutex> lock(shared_->mutex);
    g = &shared_->groups.at(member_->period_s);
    g->schedule.start(member_->id(), steadyNow());
    wake = g->markTicking();
  }
  if (wake) shared_->wakeUp(*g);
}

void SharedTimers::Timer::stop() {
  if (!member_) return;
  std::lock_guard<std::mutex> lock(shared_->mutex);
  shared_->groups.at(member_->period_s).schedule.stop(member_->id());
  ++member_->generation;  // a firing already posted checks it
}

void SharedTimers::Timer::release() {
  if (!member_) return;
  {
    std::lock_guard<std::mutex> lock(shared_->mutex);
    auto& g = shared_->groups.at(member_->period_s);
    g.schedule.remove(member_->id());
    g.members.erase(member_->id());
    ++member_->generation;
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
