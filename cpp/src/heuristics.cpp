#include "hapf/heuristics.hpp"

namespace hapf {

Heuristic Heuristic::attractive_bound(double attractive_gain) {
  if (!(std::isfinite(attractive_gain) && attractive_gain >= 0.0)) {
    throw_invalid("attractive_gain", "finite and >= 0", attractive_gain);
  }
  return Heuristic(attractive_gain);
}

}  // namespace hapf
