#include "lrwalk/parallel/mpi_evaluator.hpp"

#include <omp.h>

#include <algorithm>
#include <fstream>

#include "lrwalk/core/io.hpp"
#include "lrwalk/parallel/mpi_wire.hpp"

#ifdef LRWALK_HAVE_MPI
#include <mpi.h>
#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <mutex>
#include <optional>
#include <thread>
#include <unordered_map>

#include "lrwalk/control/genotype_io.hpp"
#include "lrwalk/core/error.hpp"
#include "lrwalk/parallel/mpi_liveness.hpp"
#include "lrwalk/parallel/mpi_signals.hpp"
#include "lrwalk/parallel/mpi_transport.hpp"
#include "lrwalk/parallel/work_queue.hpp"
#endif

namespace lrwalk::parallel::mpi {

// ---- parts shared by the builds with and without MPI ---------------------------------------------

bool built_with_mpi() {
#ifdef LRWALK_HAVE_MPI
  return true;
#else
  return false;
#endif
}

long long chunk_size(long long remaining, int threads, int total_threads, int fixed) {
  if (remaining <= 0) return 0;
  if (fixed > 0) return std::min<long long>(fixed, remaining);
  const long long t = std::max(threads, 1);
  const long long total = std::max<long long>(total_threads, t);
  // guided self-scheduling: a quarter of this rank's share of what is left
  const long long share = (remaining * t + 4 * total - 1) / (4 * total);
  return std::min(remaining, std::max(share, t));
}

std::uint64_t build_fingerprint() {
  std::uint64_t h = fnv1a("lrwalk 0.1.0");
  std::ifstream in("/proc/self/exe", std::ios::binary);
  char buf[1 << 16];
  while (in) {
    in.read(buf, sizeof buf);
    h = fnv1a(std::string_view(buf, static_cast<std::size_t>(in.gcount())), h);
  }
  return h;
}

namespace {

int resolved_threads(int threads) { return threads > 0 ? threads : omp_get_max_threads(); }

}  // namespace

#ifndef LRWALK_HAVE_MPI

// ---- without MPI: one process, rank 0 of 1 -------------------------------------------------------

Runtime::Runtime(int&, char**&) {}
Runtime::~Runtime() = default;
int Runtime::finish(int exit_code) { return exit_code; }
int rank() { return 0; }
int size() { return 1; }

std::unique_ptr<Evaluator> make_evaluator(const SessionSetup& setup, const SessionInfo&,
                                          const Options&) {
  return make_openmp_evaluator(setup.runner, resolved_threads(setup.threads));
}

int serve(const std::function<SessionSetup(const std::string&)>&, const Options&) { return 0; }
int serve_failure(const std::string&, int code) { return code; }

#else

// ---- with MPI --------------------------------------------------------------------------------------

namespace {

bool launched_by_mpi() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK"})
    if (std::getenv(v)) return true;
  return false;
}

std::string fmt_s(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", s);
  return buf;
}

// the input hash of a session: the command's fingerprint and what the runner says it is
std::uint64_t input_hash(const SessionSetup& s) {
  std::string text = s.fingerprint + "\nmodel " + s.runner->model() + "\nterrains";
  for (const auto& t : s.runner->terrain_names()) text += " " + t;
  return fnv1a(text);
}

// test hook (tests/python/test_mpi.py), compiled only into builds with the tests
// (LRWALK_TEST_HOOKS): LRWALK_TEST_MPI_FAULT=RANK:CHUNK:kill|hang makes worker RANK kill itself
// (SIGKILL) or hang when it receives its CHUNK-th chunk
struct FaultHook {
  int rank = -1;
  long long chunk = 0;
  bool hang = false;
};
FaultHook fault_hook() {
  FaultHook h;
#ifdef LRWALK_TEST_HOOKS
  const char* v = std::getenv("LRWALK_TEST_MPI_FAULT");
  if (!v) return h;
  const std::string s(v);
  const auto a = s.find(':'), b = s.rfind(':');
  if (a == std::string::npos || b == a) return h;
  h.rank = std::atoi(s.substr(0, a).c_str());
  h.chunk = std::atoll(s.substr(a + 1, b - a - 1).c_str());
  h.hang = s.substr(b + 1) == "hang";
#endif
  return h;
}

// a worker as rank 0 sees it
struct Peer {
  int rank = 0;
  long pid = 0;
  std::string host;
  int threads = 1;
  bool same_host = false;      // its pid is one of ours (same machine and pid namespace)
  bool busy = false;           // a chunk is out
  std::uint64_t begin = 0;     // ... tasks [begin, begin + count) of the current batch
  std::uint64_t count = 0;
  Clock::time_point since;     // ... sent then
  std::vector<char> has_genotype;  // genotypes of the current batch it was sent
  std::string name() const {
    return "rank " + std::to_string(rank) + " (pid " + std::to_string(pid) + " on " + host + ")";
  }
  std::string chunk() const {
    return std::to_string(count) + " trials (" + std::to_string(begin) + ".." +
           std::to_string(begin + count - 1) + " of the current batch)";
  }
  std::string died() const { return name() + " died" + (busy ? " while running " + chunk() : ""); }
};

// the genotypes of a batch by address: tasks that share one (a tournament, lrwalk eval) send it
// to each worker once, as the genotype_to_yaml text made when first needed
class BatchGenotypes {
 public:
  explicit BatchGenotypes(std::span<const EvalTask> tasks) : id_of_(tasks.size()) {
    std::unordered_map<const control::Genotype*, std::uint32_t> ids;
    for (std::size_t i = 0; i < tasks.size(); ++i) {
      const auto [it, fresh] =
          ids.try_emplace(tasks[i].genotype, static_cast<std::uint32_t>(genotypes_.size()));
      if (fresh) genotypes_.push_back(tasks[i].genotype);
      id_of_[i] = it->second;
    }
    texts_.resize(genotypes_.size());
  }
  std::size_t size() const { return genotypes_.size(); }
  /// The id of task i's genotype (0, 1, ... in order of first use).
  std::uint32_t id_of(long long task) const { return id_of_[static_cast<std::size_t>(task)]; }
  const std::string& text(std::uint32_t id) {
    if (texts_[id].empty()) texts_[id] = control::genotype_to_yaml(*genotypes_[id]);
    return texts_[id];
  }

 private:
  std::vector<const control::Genotype*> genotypes_;
  std::vector<std::uint32_t> id_of_;
  std::vector<std::string> texts_;
};

// rank 0's own share of a batch (unless it only coordinates): a thread that takes chunks from
// the work queue beside the workers and evaluates them on rank 0's OpenMP threads
class LocalShare {
 public:
  LocalShare(bool on, const TrialRunner& runner, int threads, WorkQueue& queue,
             std::span<const EvalTask> tasks, std::span<trial::TrialOutcome> out)
      : done_(!on) {
    if (!on) return;
    thread_ = std::thread([&runner, threads, &queue, tasks, out, this] {
      try {
        while (!cancel_) {
          const auto [b, c] = queue.take(threads);
          if (c == 0) break;
          const auto ub = static_cast<std::size_t>(b), uc = static_cast<std::size_t>(c);
          run_tasks_openmp(runner, tasks.subspan(ub, uc), out.subspan(ub, uc), threads);
          queue.answer(b, c);
        }
      } catch (...) {
        error_ = std::current_exception();
        failed_ = true;
      }
      done_ = true;
    });
  }
  ~LocalShare() { (void)join(); }
  LocalShare(const LocalShare&) = delete;
  LocalShare& operator=(const LocalShare&) = delete;
  bool done() const { return done_; }
  bool failed() const { return failed_; }
  /// Takes no more chunks (those under way finish).
  void cancel() { cancel_ = true; }
  /// Waits for the thread; the exception a task threw, if any.
  std::exception_ptr join() {
    if (thread_.joinable()) thread_.join();
    return error_;
  }

 private:
  std::atomic<bool> done_, failed_{false}, cancel_{false};
  std::exception_ptr error_;  // read after done_
  std::thread thread_;
};

class MpiEvaluator final : public Evaluator {
 public:
  MpiEvaluator(std::shared_ptr<const TrialRunner> runner, int threads, std::vector<Peer> peers,
               SessionInfo info, Options options)
      : runner_(std::move(runner)), threads_(threads), peers_(std::move(peers)),
        info_(std::move(info)), options_(options) {
    total_threads_ = options_.rank0_evaluates ? threads_ : 0;
    for (const auto& p : peers_) total_threads_ += p.threads;
  }

  ~MpiEvaluator() override {
    // the launcher ended the job while rank 0 was busy elsewhere: say so now
    if (sigterm_.raised()) fail_terminated();
    // end of the session: the workers drop their runner (and wait for the next session)
    const auto end = wire::encode_signal(wire::MessageType::end_session);
    for (const auto& p : peers_) send_bytes(p.rank, end, options_.timeout_s);
  }

  void evaluate(std::span<const EvalTask> tasks, std::span<trial::TrialOutcome> out) override;

 private:
  [[noreturn]] void fail(const std::string& what) const;
  [[noreturn]] void fail_terminated() const;
  // the steps of a batch: a chunk to an idle worker (false when the queue has none left), a
  // worker's answer, the fault checks (a chunk out too long, a worker process gone)
  bool send_work(Peer& p, WorkQueue& queue, std::span<const EvalTask> tasks,
                 BatchGenotypes& genotypes);
  void receive(int from, std::span<const char> bytes, WorkQueue& queue,
               std::span<trial::TrialOutcome> out, std::string& error);
  void check_faults(Clock::time_point& last_liveness) const;

  std::shared_ptr<const TrialRunner> runner_;
  int threads_;
  std::vector<Peer> peers_;
  SessionInfo info_;
  Options options_;
  int total_threads_ = 0;
  std::uint64_t batch_ = 0;
  bool broken_ = false;
  SigtermWatch sigterm_;  // the launcher ending the job while this evaluator runs
};

void MpiEvaluator::fail(const std::string& what) const {
  std::string text = "lrwalk: error: " + what + "\n";
  if (info_.fault_hint) text += "lrwalk: " + info_.fault_hint() + "\n";
  std::fputs(text.c_str(), stderr);
  std::fflush(stderr);
  if (sigterm_.raised()) std::_Exit(kRankFailureExitCode);  // the launcher is ending the job anyway
  MPI_Abort(MPI_COMM_WORLD, kRankFailureExitCode);
  std::_Exit(kRankFailureExitCode);
}

void MpiEvaluator::fail_terminated() const {
  std::vector<std::string> dead;
  for (const auto& p : peers_)
    if (p.same_host && process_gone(p.pid)) dead.push_back(p.died());
  if (!dead.empty())
    fail(join(dead, "; ") + "; the MPI job is being ended");
  fail("rank 0 received SIGTERM: the launcher (mpirun, srun) is ending the job, because a rank "
       "died (the launcher's message names it) or the job was cancelled or reached its time "
       "limit");
}

void MpiEvaluator::evaluate(std::span<const EvalTask> tasks, std::span<trial::TrialOutcome> out) {
  if (broken_) throw std::logic_error("MPI evaluator used again after a failed batch");
  const auto n = static_cast<long long>(tasks.size());
  if (n == 0) return;
  ++batch_;
  BatchGenotypes genotypes(tasks);
  for (auto& p : peers_) p.has_genotype.assign(genotypes.size(), 0);
  // the work queue: the workers' chunks and rank 0's own share come from it
  WorkQueue queue(n, total_threads_, options_.chunk);
  LocalShare local(options_.rank0_evaluates, *runner_, threads_, queue, tasks, out);

  // the polling loop: hand out chunks, collect outcomes, watch for faults
  std::string error;  // a task's error: no more work goes out; the batch fails when all are in
  auto last_liveness = Clock::now();
  std::vector<char> bytes;
  Backoff backoff;
  for (;;) {
    bool progress = false;
    if (sigterm_.raised()) fail_terminated();
    if (error.empty() && !local.failed())
      for (auto& p : peers_)
        if (!p.busy && send_work(p, queue, tasks, genotypes)) progress = true;
    int from = -1;
    while (try_receive(kAnyRank, bytes, from)) {
      receive(from, bytes, queue, out, error);
      progress = true;
    }
    if (!error.empty()) local.cancel();
    const bool any_busy =
        std::any_of(peers_.begin(), peers_.end(), [](const Peer& p) { return p.busy; });
    if (!any_busy && local.done() &&
        (queue.all_handed_out() || !error.empty() || local.failed()))
      break;
    check_faults(last_liveness);
    if (progress) backoff.reset();
    else backoff.idle();
  }
  if (const std::exception_ptr local_error = local.join()) {
    broken_ = true;
    std::rethrow_exception(local_error);
  }
  if (!error.empty()) {
    broken_ = true;
    throw std::runtime_error(error);
  }
  // every task answered exactly once
  if (!queue.complete()) fail("internal error: " + queue.answers_report());
  trials_ += n;
}

bool MpiEvaluator::send_work(Peer& p, WorkQueue& queue, std::span<const EvalTask> tasks,
                             BatchGenotypes& genotypes) {
  const auto [b, c] = queue.take(p.threads);
  if (c == 0) return false;
  wire::Work w;
  w.batch = batch_;
  w.begin = static_cast<std::uint64_t>(b);
  for (long long i = b; i < b + c; ++i) {
    const std::uint32_t id = genotypes.id_of(i);
    if (!p.has_genotype[id]) {
      w.genotypes.emplace_back(id, genotypes.text(id));
      p.has_genotype[id] = 1;
    }
    w.tasks.push_back(wire::to_wire(tasks[static_cast<std::size_t>(i)], id));
  }
  if (!send_bytes(p.rank, wire::encode(w), options_.timeout_s))
    fail(p.name() + " did not take a chunk of work within " + fmt_s(options_.timeout_s) +
         " s (--mpi-timeout)");
  p.busy = true;
  p.begin = static_cast<std::uint64_t>(b);
  p.count = static_cast<std::uint64_t>(c);
  p.since = Clock::now();
  return true;
}

void MpiEvaluator::receive(int from, std::span<const char> bytes, WorkQueue& queue,
                           std::span<trial::TrialOutcome> out, std::string& error) {
  Peer* p = nullptr;
  for (auto& q : peers_)
    if (q.rank == from) p = &q;
  if (!p) fail("a message from rank " + std::to_string(from) + ", which is not in the session");
  const auto type = wire::message_type(bytes);
  if (type != wire::MessageType::result)
    fail(p->name() + " sent message type " + std::to_string(static_cast<int>(type)) +
         " during a batch (protocol error)");
  wire::Result r = wire::decode_result(bytes);
  if (!p->busy || r.batch != batch_ || r.begin != p->begin || r.count != p->count)
    fail(p->name() + " answered trials " + std::to_string(r.begin) + "+" +
         std::to_string(r.count) + " of batch " + std::to_string(r.batch) +
         ", which it was not given (protocol error)");
  p->busy = false;
  if (!r.ok) {
    if (error.empty()) error = p->name() + ": " + r.error;
    return;
  }
  if (r.outcomes.size() != r.count)
    fail(p->name() + " sent " + std::to_string(r.outcomes.size()) + " outcomes for " +
         std::to_string(r.count) + " trials (protocol error)");
  // the local thread writes other outcomes of `out`: [begin, begin + count) is this chunk's
  std::copy(r.outcomes.begin(), r.outcomes.end(), out.begin() + static_cast<long long>(r.begin));
  queue.answer(static_cast<long long>(r.begin), static_cast<long long>(r.count));
}

void MpiEvaluator::check_faults(Clock::time_point& last_liveness) const {
  for (const auto& p : peers_)
    if (p.busy && seconds_since(p.since) > options_.timeout_s)
      fail(p.name() + " has not answered its chunk of " + p.chunk() + " within " +
           fmt_s(options_.timeout_s) +
           " s: it hangs or is too slow (raise --mpi-timeout if its chunks take longer)");
  if (seconds_since(last_liveness) > 0.5) {
    last_liveness = Clock::now();
    for (const auto& p : peers_)
      if (p.same_host && process_gone(p.pid)) fail(p.died());
  }
}

// rank 0: the session start (see the header); the peers, or InputError
std::vector<Peer> handshake(const SessionSetup& setup, int threads, const SessionInfo& info,
                            const Options& options) {
  const int ranks = size();
  const std::uint64_t build = build_fingerprint();
  const std::uint64_t input = input_hash(setup);
  const std::string host = host_name();
  const std::string pids = pid_space();
  std::vector<std::string> errors;
  const auto hello = wire::encode(wire::Hello{info.descriptor});
  for (int r = 1; r < ranks; ++r)
    if (!send_bytes(r, hello, options.timeout_s))
      errors.push_back("rank " + std::to_string(r) + " did not take the start of the session");

  std::vector<std::optional<wire::Ready>> ready(static_cast<std::size_t>(ranks));
  int answers = 0;
  const auto t0 = Clock::now();
  std::vector<char> bytes;
  while (answers < ranks - 1 && seconds_since(t0) < options.timeout_s) {
    int from = -1;
    if (!try_receive(kAnyRank, bytes, from)) {
      nap();
      continue;
    }
    if (wire::message_type(bytes) != wire::MessageType::ready) {
      errors.push_back("rank " + std::to_string(from) + " sent a message other than its set-up "
                       "answer (protocol error)");
      continue;
    }
    auto& slot = ready[static_cast<std::size_t>(from)];
    if (!slot) ++answers;
    slot = wire::decode_ready(bytes);
  }

  std::vector<Peer> peers;
  for (int r = 1; r < ranks; ++r) {
    const auto& m = ready[static_cast<std::size_t>(r)];
    if (!m) {
      errors.push_back("rank " + std::to_string(r) + " did not answer the start of the session "
                       "within " + fmt_s(options.timeout_s) + " s (--mpi-timeout): is every rank "
                       "running this lrwalk with MPI support and the same command?");
      continue;
    }
    Peer p;
    p.rank = r;
    p.pid = static_cast<long>(m->pid);
    p.host = m->host;
    p.threads = std::max(1, static_cast<int>(m->threads));
    p.same_host = !pids.empty() && m->pid_space == pids;
    if (m->build_hash != build)
      errors.push_back(p.name() + " runs a different lrwalk binary (build " + hex(m->build_hash) +
                       ", rank 0: " + hex(build) + "): run the same build on every node");
    else if (!m->ok)
      errors.push_back(p.name() + " could not set up: " + m->error);
    else if (m->input_hash != input)
      errors.push_back(p.name() + " resolved a different input (hash " + hex(m->input_hash) +
                       ", rank 0: " + hex(input) + "): every rank must see the same command "
                       "line and the same config files");
    peers.push_back(std::move(p));
  }
  const int evaluating = ranks - (options.rank0_evaluates ? 0 : 1);
  if (info.useful_tasks > 0 && evaluating > info.useful_tasks)
    errors.push_back(
        "-np " + std::to_string(ranks) + ": " + std::to_string(evaluating) + " ranks evaluate" +
        (options.rank0_evaluates ? " (rank 0 included)" : "") + " but there are only " +
        std::to_string(info.useful_tasks) + " " + info.useful_what + "; use -np " +
        std::to_string(info.useful_tasks + (options.rank0_evaluates ? 0 : 1)) +
        " or fewer (with more OpenMP threads per rank if there are cores to spare)");

  // the verdict, to every rank (one that did not answer is told too)
  const wire::Verdict v{errors.empty(), join(errors, "; ")};
  const auto verdict = wire::encode(v);
  for (int r = 1; r < ranks; ++r) send_bytes(r, verdict, 1.0);
  if (!errors.empty())
    throw InputError("MPI session refused:\n  " + join(errors, "\n  "));

  if (info.message) {
    std::string m = "MPI: " + std::to_string(ranks) + " ranks; rank 0 on " + host + " " +
                    (options.rank0_evaluates
                         ? "evaluates on " + std::to_string(threads) + " thread(s)"
                         : "coordinates");
    int total = options.rank0_evaluates ? threads : 0;
    for (const auto& p : peers) total += p.threads;
    m += ", workers:";
    for (const auto& p : peers) m += " " + std::to_string(p.rank) + "x" + std::to_string(p.threads);
    m += " (rank x threads); " + std::to_string(total) + " evaluating threads";
    info.message(m);
  }
  return peers;
}

}  // namespace

Runtime::Runtime(int& argc, char**& argv) {
  if (!launched_by_mpi()) return;
  int provided = 0;
  if (MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided) != MPI_SUCCESS) return;
  // errors come back as codes (a failed send or receive is reported as the rank's fault)
  MPI_Comm_set_errhandler(MPI_COMM_WORLD, MPI_ERRORS_RETURN);
  initialised_ = true;
}

Runtime::~Runtime() { finish(0); }

int Runtime::finish(int exit_code) {
  if (!initialised_ || finished_) return exit_code;
  finished_ = true;
  if (rank() == 0 && size() > 1) {
    // every worker leaves serve(); outcomes of chunks abandoned after an error are discarded
    const auto shutdown = wire::encode_signal(wire::MessageType::shutdown);
    const int ranks = size();
    std::vector<char> done(static_cast<std::size_t>(ranks), 0);
    for (int r = 1; r < ranks; ++r) send_bytes(r, shutdown, 60.0);
    int left = ranks - 1;
    const auto t0 = Clock::now();
    std::vector<char> bytes;
    while (left > 0 && seconds_since(t0) < 60.0) {
      int from = -1;
      if (!try_receive(kAnyRank, bytes, from)) {
        nap();
        continue;
      }
      if (!bytes.empty() && wire::message_type(bytes) == wire::MessageType::bye &&
          !done[static_cast<std::size_t>(from)]) {
        done[static_cast<std::size_t>(from)] = 1;
        --left;
      }
    }
    if (left > 0) {
      std::fprintf(stderr, "lrwalk: %d worker rank(s) did not acknowledge the end of the job "
                           "within 60 s; aborting the MPI job\n", left);
      std::fflush(stderr);
      MPI_Abort(MPI_COMM_WORLD, exit_code != 0 ? exit_code : 1);
    }
  }
  MPI_Finalize();
  return exit_code;
}

int rank() {
  int init = 0, fin = 0;
  MPI_Initialized(&init);
  MPI_Finalized(&fin);
  if (!init || fin) return 0;
  int r = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &r);
  return r;
}

int size() {
  int init = 0, fin = 0;
  MPI_Initialized(&init);
  MPI_Finalized(&fin);
  if (!init || fin) return 1;
  int s = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &s);
  return s;
}

std::unique_ptr<Evaluator> make_evaluator(const SessionSetup& setup, const SessionInfo& info,
                                          const Options& options) {
  const int threads = resolved_threads(setup.threads);
  if (size() <= 1) return make_openmp_evaluator(setup.runner, threads);
  if (!(options.timeout_s > 0)) throw InputError("--mpi-timeout: expected seconds > 0");
  if (options.chunk < 0) throw InputError("--mpi-chunk: expected trials >= 0 (0: automatic)");
  auto peers = handshake(setup, threads, info, options);
  return std::make_unique<MpiEvaluator>(setup.runner, threads, std::move(peers), info, options);
}

int serve(const std::function<SessionSetup(const std::string&)>& setup, const Options& options) {
  install_worker_sigterm();
  const FaultHook hook = fault_hook();
  const int me = rank();
  const double send_timeout_s = std::max(options.timeout_s, 3600.0);

  std::optional<SessionSetup> session;
  int threads = 1;
  std::uint64_t batch = 0;
  std::unordered_map<std::uint32_t, control::Genotype> genotypes;  // of `batch`
  long long chunks = 0;
  for (;;) {
    const std::vector<char> bytes = receive_from_root();
    switch (wire::message_type(bytes)) {
      case wire::MessageType::hello: {
        const wire::Hello h = wire::decode_hello(bytes);
        wire::Ready r;
        r.build_hash = build_fingerprint();
        r.pid = static_cast<std::int64_t>(::getpid());
        r.host = host_name();
        r.pid_space = pid_space();
        session.reset();
        try {
          session = setup(h.descriptor);
          threads = resolved_threads(session->threads);
          r.threads = threads;
          r.input_hash = input_hash(*session);
          r.ok = true;
        } catch (const std::exception& e) {
          session.reset();
          r.ok = false;
          r.error = e.what();
        }
        send_bytes(0, wire::encode(r), send_timeout_s);
        break;
      }
      case wire::MessageType::verdict:
        if (!wire::decode_verdict(bytes).ok) session.reset();
        break;
      case wire::MessageType::work: {
        const wire::Work w = wire::decode_work(bytes);
        if (++chunks == hook.chunk && me == hook.rank) {
          if (!hook.hang) ::raise(SIGKILL);
          for (;;) ::pause();
        }
        wire::Result res;
        res.batch = w.batch;
        res.begin = w.begin;
        res.count = w.tasks.size();
        try {
          if (!session) throw std::runtime_error("work outside a session (protocol error)");
          if (w.batch != batch) {
            genotypes.clear();
            batch = w.batch;
          }
          const control::ChannelLayout* layout = &session->runner->layout();
          for (const auto& [id, text] : w.genotypes)
            genotypes.insert_or_assign(
                id, control::parse_genotype(text, "genotype " + std::to_string(id) +
                                                      " of the batch (from rank 0)",
                                            {&layout, 1}));
          std::vector<EvalTask> tasks;
          tasks.reserve(w.tasks.size());
          for (const auto& t : w.tasks) {
            const auto it = genotypes.find(t.genotype);
            if (it == genotypes.end())
              throw std::runtime_error("a task refers to genotype " + std::to_string(t.genotype) +
                                       ", which was not sent (protocol error)");
            tasks.push_back(wire::from_wire(t, &it->second));
          }
          res.outcomes.resize(tasks.size());
          run_tasks_openmp(*session->runner, tasks, res.outcomes, threads);
        } catch (const std::exception& e) {
          res.ok = false;
          res.error = e.what();
          res.outcomes.clear();
        }
        send_bytes(0, wire::encode(res), send_timeout_s);
        break;
      }
      case wire::MessageType::end_session:
        session.reset();
        genotypes.clear();
        batch = 0;
        break;
      case wire::MessageType::shutdown:
        send_bytes(0, wire::encode_signal(wire::MessageType::bye), 60.0);
        return 0;
      default:
        throw std::runtime_error("rank " + std::to_string(me) + ": unexpected message type " +
                                 std::to_string(bytes.empty() ? -1 : bytes[0]) + " from rank 0");
    }
  }
}

int serve_failure(const std::string& error, int code) {
  serve([&](const std::string&) -> SessionSetup { throw std::runtime_error(error); }, Options{});
  return code;
}

#endif  // LRWALK_HAVE_MPI

}  // namespace lrwalk::parallel::mpi
