// The MPI transport of the distributed evaluator (parallel/mpi_evaluator.cpp): lrwalk's byte
// messages (parallel/mpi_wire.hpp) sent and received without ever blocking in MPI, and the
// sleeps of its polling waits. A blocking MPI receive busy-spins a core in Open MPI, which would
// take it from the threads that evaluate; a blocking send of a large message would wait for a
// hung receiver. Defined in builds with MPI only (LRWALK_HAVE_MPI), where MPI is initialised.
#pragma once

#include <algorithm>
#include <chrono>
#include <thread>
#include <vector>

namespace lrwalk::parallel::mpi {

using Clock = std::chrono::steady_clock;

inline double seconds_since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

/// A short sleep between two polls of a wait that expects an answer soon (100 us).
inline void nap() { std::this_thread::sleep_for(std::chrono::microseconds(100)); }

/// The sleeps of a long wait: 50 us doubling to 1 ms while nothing happens (a chunk takes
/// milliseconds to seconds, so the pick-up delay stays small against it), back to 50 us after
/// something did.
class Backoff {
 public:
  void idle() {
    std::this_thread::sleep_for(std::chrono::microseconds(us_));
    us_ = std::min(us_ * 2, 1000);
  }
  void reset() { us_ = 50; }

 private:
  int us_ = 50;
};

/// try_receive's source for a message from any rank.
inline constexpr int kAnyRank = -1;

/// Sends one message to rank dest without blocking on the receiver; false when it was not taken
/// within timeout_s (the send is then cancelled) or MPI failed.
bool send_bytes(int dest, const std::vector<char>& message, double timeout_s);

/// A waiting message from rank `source` (or kAnyRank), if there is one: true with its bytes and
/// its sender; false at once when none is waiting.
bool try_receive(int source, std::vector<char>& bytes, int& from);

/// A worker's wait for the next message from rank 0, however long (rank 0 may think for long,
/// and when it dies the launcher ends the job).
std::vector<char> receive_from_root();

}  // namespace lrwalk::parallel::mpi
