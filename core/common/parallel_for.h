#pragma once

#include <cstddef>
#include <functional>

namespace wsdf {

/// Runs `job(0) … job(count − 1)`, possibly concurrently, and returns when every call has returned. Core
/// code that has independent work (loop-closure searches) takes one of these from its caller instead of
/// starting threads itself: the daemon and the tools pass a worker pool's, and the default runs the jobs one
/// after the other on the calling thread. Each job must write only its own results, so that the outcome is
/// the same for any order or concurrency.
using ParallelFor = std::function<void(std::size_t count, const std::function<void(std::size_t)>& job)>;

/// The default ParallelFor: every job in index order on the calling thread.
inline void RunSerially(std::size_t count, const std::function<void(std::size_t)>& job) {
  for (std::size_t i = 0; i < count; ++i) job(i);
}

}  // namespace wsdf
