#include "hapf/parallel.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdint>
#include <exception>
#include <mutex>
#include <pthread.h>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace hapf {
namespace {

std::atomic<int> g_threads{0};

// True on a thread while it runs a pool task: the pool's workers, and a caller inside its
// own chunk. Why: a loop nested in a task would find the pool busy (its own task holds
// it) and take that for another caller; it runs on its thread instead.
thread_local bool t_in_task = false;

struct InTask {
  InTask() { t_in_task = true; }
  ~InTask() { t_in_task = false; }
};

// Read once. Why: std::thread::hardware_concurrency reads /sys/devices/system/cpu/online
// on every call (glibc), about 8.5 us here, and every parallel loop asked it: twice in
// a plan_astar query on map 1, which takes about 0.65 ms.
int hardware_threads() {
  static const int threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  return threads;
}

// Workers that live as long as the process. Why a pool: starting a thread costs tens
// of microseconds, as much as a whole pass over a 400 x 600 grid. One loop at a time
// uses the pool; a loop that finds it busy (another Python thread, GIL released) runs
// serially instead of waiting.
//
// fork() (multiprocessing's default on Linux) copies the pool but not its threads, and
// its condition variables still count the parent's waiting workers. The atfork
// handlers hold the locks across the fork, so that no loop is in flight; the child then
// abandons the copy and starts a pool of its own. The pool is never destroyed: at exit
// the process ends its idle workers.
class Pool {
 public:
  static Pool& instance() { return *current(); }

  static void before_fork() {
    instance().busy_.lock();
    instance().mutex_.lock();
  }
  static void after_fork_in_parent() {
    instance().mutex_.unlock();
    instance().busy_.unlock();
  }
  static void after_fork_in_child() { current() = new Pool(); }  // the copy is leaked

  // Runs body over [0, n) in `pieces` chunks (at least `threads`): the caller runs chunk
  // 0, then it and the workers that join the round take the next chunk not yet taken.
  // Why more chunks than threads: the rows of a map differ in work (obstacles, open
  // space), and with one chunk each the caller waited for the slower half (7% of the
  // transform's samples at x8 in sched_yield).
  //
  // Why joining instead of a chunk per worker: the caller used to wait for every worker
  // to check in, even when it had done every chunk itself, so a worker that was slow to
  // run held it: one asleep (woken in 6 to 10 us on this project's VM, idle) or one whose
  // core another thread or process had taken (until the scheduler gave it a turn). Now
  // the caller closes the round when its chunks run out and waits only for the workers
  // that joined it; a worker that wakes after the round closed leaves it alone. With a
  // busy process on the other core, a field assembly on map 1 took 413 instead of 429 us
  // (medians of 10 runs, alternating).
  bool try_run(int threads, Index n, Index pieces, const std::function<void(Index, Index)>& body) {
    std::unique_lock<std::mutex> busy(busy_, std::try_to_lock);
    if (!busy.owns_lock()) return false;
    ensure_workers(threads - 1);
    std::vector<std::exception_ptr> errors(static_cast<size_t>(threads));
    // 1. The task, published by the gate's opening (release): a worker that joins the
    //    round (acquire) sees it.
    body_ = &body;
    errors_ = &errors;
    n_ = n;
    chunk_ = (n + pieces - 1) / pieces;
    pieces_ = (n + chunk_ - 1) / chunk_;
    next_piece_.store(1, std::memory_order_relaxed);  // chunk 0 is the caller's
    failed_.store(false, std::memory_order_relaxed);
    active_ = threads - 1;
    done_.store(0, std::memory_order_relaxed);
    const std::uint64_t round = round_.load(std::memory_order_relaxed) + 1;
    gate_.store((round << kRoundShift) | kOpen, std::memory_order_release);
    // 2. The round, announced to the workers that spin or sleep.
    {
      std::lock_guard<std::mutex> lock(mutex_);  // no lost wake-up for a worker about to sleep
      round_.store(round, std::memory_order_release);
    }
    wake_.notify_all();
    // 3. The caller's share: chunk 0, then whatever no worker has taken.
    {
      const InTask in_task;
      run_pieces(0, errors[0]);
    }
    // 4. The round closes: no worker joins it from now on, and those that did finish
    //    within a chunk (every chunk is taken by now). Spin, then yield.
    const std::uint64_t gate = gate_.fetch_and(~kOpen, std::memory_order_acq_rel);
    const auto joined = static_cast<int>(gate & kJoinedMask);
    for (int spins = 0; done_.load(std::memory_order_acquire) != joined; ++spins) {
      if (spins > 4096) std::this_thread::yield();
    }
    body_ = nullptr;
    for (auto& e : errors) {
      if (e) std::rethrow_exception(e);
    }
    return true;
  }

 private:
  Pool() = default;

  static Pool*& current() {
    static Pool* pool = [] {
      pthread_atfork(&Pool::before_fork, &Pool::after_fork_in_parent, &Pool::after_fork_in_child);
      return new Pool();
    }();
    return pool;
  }

  void ensure_workers(int count) {
    while (static_cast<int>(workers_.size()) < count) {
      const int id = static_cast<int>(workers_.size()) + 1;
      // The current round is read here, before it is published: read in the new thread,
      // it could already be the next one, which the worker would then skip.
      const std::uint64_t seen = round_.load(std::memory_order_acquire);
      workers_.emplace_back([this, id, seen] { work(id, seen); });
      workers_.back().detach();
    }
  }

  // Why spin before sleeping: a distance transform is two rounds back to back, and
  // waking a sleeping thread (a futex, on a VM an interprocessor interrupt) costs about
  // as much as a round on a small grid. Why only ~50 us: that covers the rounds of one
  // call and calls in a tight loop, and a longer spin costs more than it saves on a
  // shared host, where a spinning worker takes CPU time from the threads that do work.
  // Measured (400 x 600 EDT against OpenCV's, alternating, 41 calls per trial, one noisy
  // hour): median ratio 1.06 with a 200 us spin, 0.66 with 20 us and 0.71 with 50 us.
  void work(int id, std::uint64_t seen) {
    t_in_task = true;  // a worker runs nothing but tasks
    for (;;) {
      const auto spin_until = std::chrono::steady_clock::now() + std::chrono::microseconds(50);
      while (round_.load(std::memory_order_acquire) == seen &&
             std::chrono::steady_clock::now() < spin_until) {
      }
      if (round_.load(std::memory_order_acquire) == seen) {
        std::unique_lock<std::mutex> lock(mutex_);
        wake_.wait(lock, [&] { return round_.load(std::memory_order_acquire) != seen; });
      }
      seen = round_.load(std::memory_order_acquire);
      if (!join(seen)) continue;  // closed already, or a later round is being set up
      if (id <= active_) {
        run_pieces(next_piece_.fetch_add(1, std::memory_order_relaxed),
                   (*errors_)[static_cast<size_t>(id)]);
      }
      done_.fetch_add(1, std::memory_order_release);
    }
  }

  // Counts this worker in round `round` if that round is still open: then the caller
  // waits for it, and the task stays valid until it reports done.
  bool join(std::uint64_t round) {
    std::uint64_t gate = gate_.load(std::memory_order_acquire);
    while ((gate >> kRoundShift) == (round & kRoundMask) && (gate & kOpen) != 0) {
      if (gate_.compare_exchange_weak(gate, gate + 1, std::memory_order_acq_rel,
                                      std::memory_order_acquire)) {
        return true;
      }
    }
    return false;
  }

  // A participant's share of the round: `piece` (its first), then chunks taken in turn,
  // until none is left or a chunk has thrown (its error goes to `error`).
  void run_pieces(Index piece, std::exception_ptr& error) {
    try {
      for (; piece < pieces_ && !failed_.load(std::memory_order_relaxed);
           piece = next_piece_.fetch_add(1, std::memory_order_relaxed)) {
        const Index begin = piece * chunk_;
        const Index end = std::min(n_, begin + chunk_);
        if (begin < end) (*body_)(begin, end);
      }
    } catch (...) {
      error = std::current_exception();
      failed_.store(true, std::memory_order_relaxed);
    }
  }

  // The gate word: the round's low 32 bits in its high half, kOpen while workers may
  // join, and below it the number of workers that joined.
  static constexpr int kRoundShift = 32;
  static constexpr std::uint64_t kRoundMask = 0xffffffffu;
  static constexpr std::uint64_t kOpen = std::uint64_t{1} << 31;
  static constexpr std::uint64_t kJoinedMask = kOpen - 1;

  std::mutex busy_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::vector<std::thread> workers_;
  const std::function<void(Index, Index)>* body_ = nullptr;
  std::vector<std::exception_ptr>* errors_ = nullptr;
  Index n_ = 0;
  Index chunk_ = 0;
  Index pieces_ = 0;
  std::atomic<Index> next_piece_{0};
  std::atomic<bool> failed_{false};
  int active_ = 0;
  std::atomic<int> done_{0};             // joined workers that have finished the round
  std::atomic<std::uint64_t> gate_{0};   // round, open, joined (kRoundShift, kOpen)
  std::atomic<std::uint64_t> round_{0};  // the latest round, for workers to wake on
};

}  // namespace

void set_num_threads(int threads) {
  if (threads < 0) throw std::invalid_argument("threads must be >= 0");
  g_threads = threads;
}

bool num_threads_automatic() { return g_threads.load() == 0; }

int num_threads(Index work, Index grain) {
  int limit = g_threads.load();
  if (limit == 0) limit = hardware_threads();
  // A grain keeps small passes serial: splitting them costs more than it saves.
  const Index useful = std::max<Index>(1, work / std::max<Index>(1, grain));
  return static_cast<int>(std::min<Index>(limit, useful));
}

namespace {

// Until when loops run serially because callers met at the pool: steady-clock ticks.
std::atomic<std::int64_t> g_contended_until{0};
// The window's length, steady-clock ticks.
std::atomic<std::int64_t> g_window_ticks{
    std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::milliseconds(20))
        .count()};

std::int64_t now_ticks() { return std::chrono::steady_clock::now().time_since_epoch().count(); }

}  // namespace

void set_contention_window(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0.0) {
    throw std::invalid_argument("contention window must be finite and >= 0 seconds, got " +
                                std::to_string(seconds));
  }
  g_window_ticks.store(std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                           std::chrono::duration<double>(seconds))
                           .count(),
                       std::memory_order_relaxed);
}

double contention_window() {
  return std::chrono::duration<double>(
             std::chrono::steady_clock::duration(g_window_ticks.load(std::memory_order_relaxed)))
      .count();
}

void clear_contention() { g_contended_until.store(0, std::memory_order_relaxed); }

void parallel_for(Index n, Index grain, const std::function<void(Index, Index)>& body) {
  const int threads = num_threads(n, grain);
  // Why a window: independent calls from two Python threads take turns at the pool, so
  // the one holding it spreads its loop over the cores that the other needs, and the
  // workers' spin after each round takes more. Once a loop finds the pool busy, every
  // loop runs on its caller's thread for the window (20 ms unless set; renewed while
  // callers keep meeting): concurrent callers then each get a core, and a lone caller
  // gets the pool back a window after the others stop.
  if (threads <= 1 || t_in_task || now_ticks() < g_contended_until.load(std::memory_order_relaxed)) {
    body(0, n);
    return;
  }
  // Up to 4 chunks a thread, none below the grain.
  const Index pieces =
      std::max<Index>(threads, std::min<Index>(Index{4} * threads, n / std::max<Index>(1, grain)));
  if (!Pool::instance().try_run(threads, n, pieces, body)) {
    g_contended_until.store(now_ticks() + g_window_ticks.load(std::memory_order_relaxed),
                            std::memory_order_relaxed);
    body(0, n);
  }
}

void run_both(const std::function<void()>& first, const std::function<void()>& second) {
  // Two items of grain 1, so two chunks: the calling thread takes item 0 and a worker
  // item 1, or the caller both, in order, when the pool is busy, contended or limited to
  // one thread.
  parallel_for(2, 1, [&](Index begin, Index end) {
    for (Index i = begin; i < end; ++i) (i == 0 ? first : second)();
  });
}

}  // namespace hapf
