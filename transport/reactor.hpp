// The Reactor: a receive thread's data wakes the owner's thread only when there is work for it.
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <functional>
#include <mutex>

namespace swarm::transport {

// Lets a process react on the DDS receive thread without ever blocking it: the thread does the
// work if nobody else is doing it, else it leaves a note for whoever is. (Blocking there would
// invert the lock order with the DDS reader's own mutex, which the owner needs to take data.)
class Reactor {
 public:
  // `work` runs with work_mutex() held, on the DDS thread from on_data() or on the owner's; it
  // returns true when the owner should wake up.
  explicit Reactor(std::function<bool()> work) : work_(std::move(work)) {}

  void on_data() {
    if (closed_.load()) return;
    bool wake = true;  // busy elsewhere: the owner must look again
    if (work_mu_.try_lock()) {
      wake = !closed_.load() && work_();
      work_mu_.unlock();
    }
    if (wake) note();
  }
  // The owner: do the work now (blocking for the mutex is fine on this thread).
  void work() {
    std::lock_guard<std::mutex> lock(work_mu_);
    work_();
  }
  // The owner: sleep until a note or `max`, whichever first.
  void wait(std::chrono::microseconds max) {
    std::unique_lock<std::mutex> lock(note_mu_);
    note_cv_.wait_for(lock, max, [this] { return noted_; });
    noted_ = false;
  }
  void note() {
    {
      std::lock_guard<std::mutex> lock(note_mu_);
      noted_ = true;
    }
    note_cv_.notify_one();
  }
  // After close() returns, on_data() touches nothing (callbacks may still be in flight).
  void close() {
    std::lock_guard<std::mutex> lock(work_mu_);
    closed_.store(true);
  }
  std::mutex& work_mutex() { return work_mu_; }

 private:
  std::function<bool()> work_;
  std::mutex work_mu_;
  std::mutex note_mu_;
  std::condition_variable note_cv_;
  bool noted_ = false;
  std::atomic<bool> closed_{false};
};

}  // namespace swarm::transport
