#include "arrays.hpp"
#include "hapf/field_pool.hpp"
#include "hapf/memory.hpp"
#include "hapf/parallel.hpp"

namespace hapf::py_bind {

void bind_parallel(py::module_& m) {
  m.def(
      "set_num_threads",
      [](int threads) {
        if (threads < 0) throw py::value_error("threads must be >= 0, got " + std::to_string(threads));
        set_num_threads(threads);
      },
      py::arg("threads"),
      "Threads that one call's grid passes (distance transform, fields) may use; 0, the default, "
      "means one per hardware thread, except that a distance transform of a map below 2 Mi cells "
      "then runs on its caller's thread, leaving the other cores to concurrent callers (a set "
      "count uses them from 32k cells). Calls from several Python threads run in parallel anyway: "
      "every call that loops over a grid releases the GIL.");
  m.def(
      "set_memory_limit",
      [](std::int64_t bytes) {
        if (bytes < 0) throw py::value_error("bytes must be >= 0, got " + std::to_string(bytes));
        set_memory_limit(static_cast<std::size_t>(bytes));
      },
      py::arg("bytes"),
      "Bytes one call may allocate; a call that would need more raises MemoryError naming the "
      "sizes, before allocating. 0, the default, means the memory available at the time.");
  m.def("get_memory_limit", []() { return memory_limit(); },
        "Bytes one call may allocate at the moment.");
  m.def("kept_buffer_bytes", []() { return field_pool_bytes(); },
        "Bytes of released field buffers kept for the next call of their size (at most 256 MiB): "
        "a repeated call then writes into memory already mapped instead of faulting in fresh pages.");
  m.def(
      "release_kept_buffers", []() { clear_field_pool(); },
      "Frees the field buffers kept for reuse (kept_buffer_bytes() becomes 0).");
  m.def(
      "get_num_threads", []() { return num_threads(1 << 30, 1); },
      "Threads that one call's grid passes use at most.");
  m.def(
      "set_contention_window", [](double seconds) { set_contention_window(seconds); },
      py::arg("seconds"),
      "Seconds (default 0.02) for which, once a grid pass finds the thread pool busy with "
      "another caller's, every pass runs on its caller's thread, so that concurrent callers "
      "each keep a core; 0 turns it off. ValueError on a negative or non-finite value.");
  m.def("get_contention_window", []() { return contention_window(); },
        "The contention window, seconds (set_contention_window).");
  m.def(
      "clear_contention", []() { clear_contention(); },
      "Ends the current contention window at once: the next grid pass may use the pool.");
}

}  // namespace hapf::py_bind
