#include "arrays.hpp"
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
      "means one per hardware thread. Calls from several Python threads run in parallel anyway: "
      "every call that loops over a grid releases the GIL.");
  m.def(
      "get_num_threads", []() { return num_threads(1 << 30, 1); },
      "Threads that one call's grid passes use at most.");
}

}  // namespace hapf::py_bind
