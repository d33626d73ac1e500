#include "hapf/field_pool.hpp"

#include "hapf/memory.hpp"

#include <deque>
#include <mutex>
#include <utility>

namespace hapf {
namespace {

std::size_t bytes_of(const FieldArray& field) {
  return static_cast<std::size_t>(field.size()) * sizeof(double);
}

class FieldPool {
 public:
  FieldArray take(Index rows, Index cols) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      // The newest first: it is the likeliest to be resident and warm.
      for (auto it = kept_.rbegin(); it != kept_.rend(); ++it) {
        if (it->size() == rows * cols) {
          FieldArray field = std::move(*it);
          kept_.erase(std::next(it).base());
          bytes_ -= bytes_of(field);
          field.resize(rows, cols);  // the same number of cells: no reallocation
          return field;
        }
      }
    }
    return dense_field(rows, cols);
  }

  void give(FieldArray& field) {
    const std::size_t bytes = bytes_of(field);
    if (bytes < kFieldPoolMinBytes || bytes > kFieldPoolBytes) {
      field = FieldArray();  // frees it
      return;
    }
    FieldArray kept = std::move(field);
    std::deque<FieldArray> evicted;  // freed outside the lock
    {
      std::lock_guard<std::mutex> lock(mutex_);
      // Why evict the oldest rather than refuse the newest: a program that moves to a
      // map of another size should not keep paying for buffers of the old one.
      while (bytes_ + bytes > kFieldPoolBytes) {
        bytes_ -= bytes_of(kept_.front());
        evicted.push_back(std::move(kept_.front()));
        kept_.pop_front();
      }
      kept_.push_back(std::move(kept));
      bytes_ += bytes;
    }
  }

  std::size_t bytes() {
    std::lock_guard<std::mutex> lock(mutex_);
    return bytes_;
  }

  void clear() {
    std::deque<FieldArray> freed;
    std::lock_guard<std::mutex> lock(mutex_);
    freed.swap(kept_);
    bytes_ = 0;
  }

 private:
  std::mutex mutex_;
  std::deque<FieldArray> kept_;
  std::size_t bytes_ = 0;
};

// Never destroyed: numpy arrays and results may hand buffers back during interpreter
// shutdown, after static destructors have run.
FieldPool& pool() {
  static FieldPool* instance = new FieldPool();
  return *instance;
}

}  // namespace

FieldArray pooled_field(Index rows, Index cols) { return pool().take(rows, cols); }

void recycle_field(FieldArray& field) { pool().give(field); }

std::size_t field_pool_bytes() { return pool().bytes(); }

void clear_field_pool() { pool().clear(); }

}  // namespace hapf
