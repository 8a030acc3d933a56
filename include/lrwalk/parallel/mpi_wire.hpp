// The messages of distributed evaluation (docs/CLUSTER.md, "Message protocol"): what rank 0 and
// the worker ranks say to each other, as byte buffers. Independent of MPI itself, so that the
// encoding is tested in every build. Numbers travel as their native bytes: every rank runs the
// same binary on the same architecture (the start-up handshake checks the build hash), so a
// double arrives with exactly the bits it left with.
#pragma once

#include <array>
#include <cstdint>
#include <cstring>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "lrwalk/parallel/evaluator.hpp"
#include "lrwalk/trial/trial.hpp"

namespace lrwalk::parallel::wire {

/// The first byte of every message.
enum class MessageType : std::uint8_t {
  hello = 1,    ///< 0 -> worker: a session starts (descriptor of what to set up)
  ready,        ///< worker -> 0: set up (fingerprints, threads, pid, host) or the error
  verdict,      ///< 0 -> worker: the session goes ahead, or is refused (reason)
  work,         ///< 0 -> worker: a chunk of tasks (and the genotypes it has not seen yet)
  result,       ///< worker -> 0: the outcomes of a chunk, or the error one of its tasks threw
  end_session,  ///< 0 -> worker: the session's runner is no longer needed
  shutdown,     ///< 0 -> worker: leave serve() (the program ends)
  bye,          ///< worker -> 0: acknowledges shutdown
};

/// Appends trivially copyable values and strings to a byte buffer.
class Writer {
 public:
  explicit Writer(MessageType type) { put(type); }
  template <class T>
  Writer& put(const T& x) {
    static_assert(std::is_trivially_copyable_v<T>);
    const auto* p = reinterpret_cast<const char*>(&x);
    bytes_.insert(bytes_.end(), p, p + sizeof(T));
    return *this;
  }
  Writer& put_string(std::string_view s) {
    put(static_cast<std::uint64_t>(s.size()));
    bytes_.insert(bytes_.end(), s.begin(), s.end());
    return *this;
  }
  std::vector<char> take() { return std::move(bytes_); }

 private:
  std::vector<char> bytes_;
};

/// Reads what a Writer wrote; throws std::runtime_error on a short or malformed message.
class Reader {
 public:
  explicit Reader(std::span<const char> bytes) : bytes_(bytes) {}
  template <class T>
  T get() {
    static_assert(std::is_trivially_copyable_v<T>);
    need(sizeof(T));
    T x;
    std::memcpy(&x, bytes_.data() + pos_, sizeof(T));
    pos_ += sizeof(T);
    return x;
  }
  std::string get_string() {
    const auto n = get<std::uint64_t>();
    need(n);
    std::string s(bytes_.data() + pos_, n);
    pos_ += n;
    return s;
  }
  bool at_end() const { return pos_ == bytes_.size(); }

 private:
  void need(std::size_t n) const {
    if (n > bytes_.size() - pos_)
      throw std::runtime_error("malformed lrwalk MPI message (" + std::to_string(bytes_.size()) +
                               " bytes, read past the end at " + std::to_string(pos_) + ")");
  }
  std::span<const char> bytes_;
  std::size_t pos_ = 0;
};

/// The type of a message (its first byte); throws on an empty message.
MessageType message_type(std::span<const char> bytes);

/// A session starts: the worker builds its runner for `descriptor` (what it means is the
/// command's business, e.g. the run directory to resume).
struct Hello {
  std::string descriptor;
};
std::vector<char> encode(const Hello& m);
Hello decode_hello(std::span<const char> bytes);

/// A worker's answer to Hello.
struct Ready {
  bool ok = false;
  std::string error;              ///< why the set-up failed (when !ok)
  std::uint64_t build_hash = 0;   ///< build_fingerprint() of the worker's binary
  std::uint64_t input_hash = 0;   ///< hash of the worker's SessionSetup::fingerprint text
  std::int32_t threads = 1;       ///< OpenMP threads the worker evaluates with
  std::int64_t pid = 0;
  std::string host;
  /// Which pids `pid` is one of: the kernel's boot id and the pid namespace; rank 0 watches
  /// the process of a worker with its own pid space (same machine and container).
  std::string pid_space;
};
std::vector<char> encode(const Ready& m);
Ready decode_ready(std::span<const char> bytes);

/// Rank 0's decision after the handshake.
struct Verdict {
  bool ok = false;
  std::string reason;  ///< why the session was refused
};
std::vector<char> encode(const Verdict& m);
Verdict decode_verdict(std::span<const char> bytes);

/// One task on the wire: an EvalTask with its genotype as an index into the batch's genotypes.
struct WireTask {
  std::uint32_t genotype = 0;
  std::int32_t key_size = 4;
  std::int32_t terrain = 0;
  std::array<std::uint64_t, 4> terrain_key{};
  double torque_budget_Nms = 0;
  double roughness = 1;
  double work_budget_J = -1;
};

/// A chunk: tasks [begin, begin + tasks.size()) of batch `batch`, with the genotypes (as
/// genotype_to_yaml text) that this worker has not been sent before in this batch.
struct Work {
  std::uint64_t batch = 0;
  std::uint64_t begin = 0;
  std::vector<std::pair<std::uint32_t, std::string>> genotypes;
  std::vector<WireTask> tasks;
};
std::vector<char> encode(const Work& m);
Work decode_work(std::span<const char> bytes);

/// The answer to a chunk: one outcome per task, in order, or the error a task threw.
struct Result {
  std::uint64_t batch = 0;
  std::uint64_t begin = 0;
  std::uint64_t count = 0;  ///< tasks in the chunk (outcomes.size() when ok)
  bool ok = true;
  std::string error;
  std::vector<trial::TrialOutcome> outcomes;
};
std::vector<char> encode(const Result& m);
Result decode_result(std::span<const char> bytes);

/// Messages without a body (end_session, shutdown, bye).
std::vector<char> encode_signal(MessageType type);

/// A task for the wire, and back (genotype pointer supplied by the receiver).
WireTask to_wire(const EvalTask& t, std::uint32_t genotype);
EvalTask from_wire(const WireTask& t, const control::Genotype* genotype);


}  // namespace lrwalk::parallel::wire
