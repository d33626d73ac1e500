#include "hapf/parallel.hpp"

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <pthread.h>
#include <stdexcept>
#include <thread>
#include <vector>

namespace hapf {
namespace {

std::atomic<int> g_threads{0};

int hardware_threads() { return static_cast<int>(std::max(1u, std::thread::hardware_concurrency())); }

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

  bool try_run(int threads, Index n, const std::function<void(Index, Index)>& body) {
    std::unique_lock<std::mutex> busy(busy_, std::try_to_lock);
    if (!busy.owns_lock()) return false;
    ensure_workers(threads - 1);
    const Index chunk = (n + threads - 1) / threads;
    std::vector<std::exception_ptr> errors(static_cast<size_t>(threads));
    {
      std::lock_guard<std::mutex> lock(mutex_);
      body_ = &body;
      errors_ = &errors;
      n_ = n;
      chunk_ = chunk;
      active_ = threads - 1;
      pending_ = threads - 1;
      ++round_;
    }
    wake_.notify_all();
    try {
      body(0, std::min(n, chunk));
    } catch (...) {
      errors[0] = std::current_exception();
    }
    {
      std::unique_lock<std::mutex> lock(mutex_);
      done_.wait(lock, [this] { return pending_ == 0; });
      body_ = nullptr;
    }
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
      workers_.emplace_back([this, id] { work(id); });
      workers_.back().detach();
    }
  }

  void work(int id) {
    unsigned long seen = 0;
    for (;;) {
      const std::function<void(Index, Index)>* body;
      Index begin, end;
      std::vector<std::exception_ptr>* errors;
      {
        std::unique_lock<std::mutex> lock(mutex_);
        wake_.wait(lock, [&] { return round_ != seen && id <= active_; });
        seen = round_;
        body = body_;
        errors = errors_;
        begin = std::min(n_, id * chunk_);
        end = std::min(n_, begin + chunk_);
      }
      try {
        if (begin < end) (*body)(begin, end);
      } catch (...) {
        (*errors)[static_cast<size_t>(id)] = std::current_exception();
      }
      {
        std::lock_guard<std::mutex> lock(mutex_);
        if (--pending_ == 0) done_.notify_one();
      }
    }
  }

  std::mutex busy_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::condition_variable done_;
  std::vector<std::thread> workers_;
  const std::function<void(Index, Index)>* body_ = nullptr;
  std::vector<std::exception_ptr>* errors_ = nullptr;
  Index n_ = 0;
  Index chunk_ = 0;
  int active_ = 0;
  int pending_ = 0;
  unsigned long round_ = 0;
};

}  // namespace

void set_num_threads(int threads) {
  if (threads < 0) throw std::invalid_argument("threads must be >= 0");
  g_threads = threads;
}

int num_threads(Index work, Index grain) {
  int limit = g_threads.load();
  if (limit == 0) limit = hardware_threads();
  // A grain keeps small passes serial: splitting them costs more than it saves.
  const Index useful = std::max<Index>(1, work / std::max<Index>(1, grain));
  return static_cast<int>(std::min<Index>(limit, useful));
}

void parallel_for(Index n, Index grain, const std::function<void(Index, Index)>& body) {
  const int threads = num_threads(n, grain);
  if (threads <= 1 || !Pool::instance().try_run(threads, n, body)) body(0, n);
}

}  // namespace hapf
