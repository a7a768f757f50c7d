// A fixed pool of worker threads over independent runs, and an ordered hand-over of results.
#include "orchestrator/batch.hpp"

#include <unistd.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <exception>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>

namespace swarm::orchestrator {

std::vector<Scenario> replicate(const Scenario& s) {
  std::vector<Scenario> out;
  for (std::uint32_t k = 0; k < s.replicates(); ++k) {
    Scenario c = s;
    c.set_seed(s.seed() + k);
    c.set_replicates(1);
    out.push_back(std::move(c));
  }
  return out;
}

void run_batch(const std::vector<Scenario>& runs, const BatchOptions& options,
               const std::function<void(std::size_t, RunResult&)>& on_result) {
  const std::size_t n = runs.size();
  std::vector<std::optional<RunResult>> done(n);
  std::vector<std::atomic<double>> progress(n);
  for (auto& p : progress) p.store(0.0);
  std::atomic<std::size_t> next{0};
  std::atomic<std::size_t> finished{0};
  std::mutex mu;
  std::condition_variable cv;
  std::exception_ptr error;
  std::size_t handed = 0;

  auto deliver_ready = [&] {  // with mu held
    while (handed < n && done[handed]) {
      on_result(handed, *done[handed]);
      done[handed].reset();  // results can be large; keep only what is waiting
      ++handed;
    }
  };

  auto worker = [&] {
    while (true) {
      const std::size_t i = next.fetch_add(1);
      if (i >= n) return;
      {
        std::lock_guard<std::mutex> lock(mu);
        if (error) return;
      }
      try {
        RunOptions ro = options.run;
        ro.progress = &progress[i];
        RunResult r = run_in_process(runs[i], ro);
        std::lock_guard<std::mutex> lock(mu);
        done[i] = std::move(r);
        deliver_ready();
      } catch (...) {
        std::lock_guard<std::mutex> lock(mu);
        if (!error) error = std::current_exception();
      }
      ++finished;
      cv.notify_all();
    }
  };

  const unsigned threads = std::max(1u, std::min<unsigned>(options.threads, n ? n : 1));
  std::vector<std::thread> pool;
  for (unsigned t = 0; t < threads; ++t) pool.emplace_back(worker);

  // A terminal gets a bar redrawn in place; a log file (nohup, CI) a line every 30 s.
  const bool tty = isatty(STDERR_FILENO);
  if (options.progress_bar) {
    const auto start = std::chrono::steady_clock::now();
    auto last_line = start;
    std::unique_lock<std::mutex> lock(mu);
    while (finished.load() < n && !error) {
      cv.wait_for(lock, std::chrono::milliseconds(250));
      double sum = 0;
      for (auto& p : progress) sum += std::min(1.0, p.load());
      const double frac = n ? sum / n : 1.0;
      const auto now = std::chrono::steady_clock::now();
      if (tty) {
        const int width = 30, fill = static_cast<int>(frac * width);
        std::fprintf(stderr, "\r[%.*s%*s] %3d%%  %zu/%zu runs", fill,
                     "##############################", width - fill, "",
                     static_cast<int>(frac * 100), finished.load(), n);
      } else if (now - last_line >= std::chrono::seconds(30)) {
        last_line = now;
        std::fprintf(stderr, "%3d%%  %zu/%zu runs  %.0f s\n", static_cast<int>(frac * 100),
                     finished.load(), n, std::chrono::duration<double>(now - start).count());
      }
      std::fflush(stderr);
    }
  }
  for (auto& t : pool) t.join();
  if (options.progress_bar && tty) std::fprintf(stderr, "\r%*s\r", 60, "");
  if (error) std::rethrow_exception(error);
}

}  // namespace swarm::orchestrator
