#include "lrwalk/trial/runner.hpp"

#include <span>

namespace lrwalk::trial {

Rng task_terrain_rng(const EvalTask& t) {
  return Rng(StreamPurpose::terrain,
             std::span<const std::uint64_t>(t.terrain_key.data(),
                                            static_cast<std::size_t>(t.key_size)));
}

}  // namespace lrwalk::trial
