// Distributed evaluation (parallel/mpi_wire.hpp, parallel/mpi_evaluator.hpp): every message
// round-trips bit-exactly (outcomes with NaN and -0, genotypes through their YAML text), the
// guided chunks cover a batch exactly once, the one-process evaluator gives the serial outcomes,
// and (with MPI and mpirun present) `mpirun -np 2 lrwalk eval` writes the bytes of the
// single-process run. The multi-rank evolution, fault and bad-input tests are in
// tests/python/test_mpi.py.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "lrwalk/control/genotype_io.hpp"
#include "lrwalk/core/io.hpp"
#include "lrwalk/evolve/population.hpp"
#include "lrwalk/parallel/mpi_evaluator.hpp"
#include "lrwalk/parallel/mpi_wire.hpp"
#include "lrwalk/trial/runner2d.hpp"
#include "lrwalk/trial/sensors.hpp"
#include "lrwalk/trial/trial.hpp"
#include "lrwalk/walker/walker.hpp"

#include "lrwalk_binary.hpp"

namespace lrwalk::parallel {
namespace {

namespace fs = std::filesystem;

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

template <class M>
void expect_same_bits(const M& a, const M& b, const char* what) {
  ASSERT_EQ(a.rows(), b.rows()) << what;
  ASSERT_EQ(a.cols(), b.cols()) << what;
  for (Eigen::Index i = 0; i < a.size(); ++i)
    EXPECT_TRUE(same_bits(a.data()[i], b.data()[i])) << what << " " << i;
}

void expect_same_bits(const std::vector<double>& a, const std::vector<double>& b,
                      const char* what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_TRUE(same_bits(a[i], b[i])) << what << " " << i;
}

// a FIL genotype with many random weights, centred on the shipped walker
std::vector<control::Genotype> random_genotypes(int count) {
  const auto& layout = trial::sensor_layout();
  const auto centre = walker::load_genotype(std::string(LRWALK_SOURCE_DIR) +
                                             "/tests/data/mpi_walker.yaml");
  return evolve::bootstrap_population(centre, control::ConnectionMask::fil(layout), "fil", 0.3,
                                      count, 11, 1, false);
}

TEST(MpiWire, GenotypeYamlRoundTripIsBitExact) {
  auto genotypes = random_genotypes(6);
  // awkward values too: -0, a third, a tenth, tiny and large
  auto& g = genotypes[0];
  const std::vector<double> odd = {-0.0, 1.0 / 3.0, 0.1, 1e-300, -7.25e+200, 123456789.123456789};
  int k = 0;
  for (Eigen::Index i = 0; i < g.w_walk.size() && k < static_cast<int>(odd.size()); ++i)
    if (g.w_walk.data()[i] != 0.0) g.w_walk.data()[i] = odd[static_cast<std::size_t>(k++)];
  for (const auto& a : genotypes) {
    const control::Genotype b = walker::parse_genotype(control::genotype_to_yaml(a), "test");
    expect_same_bits(a.w_walk, b.w_walk, "w_walk");
    expect_same_bits(a.w_init, b.w_init, "w_init");
    expect_same_bits(a.learning_rate, b.learning_rate, "learning_rate");
    expect_same_bits(a.kp, b.kp, "kp");
    expect_same_bits(a.kd, b.kd, "kd");
    expect_same_bits(a.normalisation.scale, b.normalisation.scale, "scale");
    expect_same_bits(a.normalisation.shift, b.normalisation.shift, "shift");
    EXPECT_TRUE(same_bits(a.t_init_s, b.t_init_s));
    EXPECT_TRUE(same_bits(a.output_scale, b.output_scale));
    EXPECT_TRUE(a.mask == b.mask);
    EXPECT_EQ(a.mask_name, b.mask_name);
    EXPECT_EQ(a.output, b.output);
    EXPECT_EQ(a.gait_initiation, b.gait_initiation);
    EXPECT_EQ(a.layout.model, b.layout.model);
  }
}

TEST(MpiWire, WorkAndResultRoundTrip) {
  wire::Work w;
  w.batch = 7;
  w.begin = 40;
  w.genotypes = {{0, "lrwalk_genotype: 1\n"}, {3, std::string("a\0b", 3)}};
  EvalTask t;
  t.terrain_key = {1, 2, 3, 0xffffffffffffffffull};
  t.torque_budget_Nms = 1000.5;
  t.terrain = 2;
  t.roughness = 0.3;
  t.key_size = 2;
  w.tasks = {wire::to_wire(t, 3), wire::to_wire(EvalTask{}, 0)};
  const wire::Work v = wire::decode_work(wire::encode(w));
  EXPECT_EQ(v.batch, 7u);
  EXPECT_EQ(v.begin, 40u);
  EXPECT_EQ(v.genotypes, w.genotypes);
  ASSERT_EQ(v.tasks.size(), 2u);
  const control::Genotype g;
  const EvalTask u = wire::from_wire(v.tasks[0], &g);
  EXPECT_EQ(v.tasks[0].genotype, 3u);
  EXPECT_EQ(u.genotype, &g);
  EXPECT_EQ(u.terrain_key, t.terrain_key);
  EXPECT_EQ(u.key_size, 2);
  EXPECT_EQ(u.terrain, 2);
  EXPECT_TRUE(same_bits(u.torque_budget_Nms, t.torque_budget_Nms));
  EXPECT_TRUE(same_bits(u.roughness, t.roughness));

  wire::Result r;
  r.batch = 7;
  r.begin = 40;
  r.count = 2;
  trial::TrialOutcome o;
  o.fitness_m = 12.3456789;
  o.fell = true;
  o.reason = trial::EndReason::hip_low;
  o.cmt = std::numeric_limits<double>::quiet_NaN();
  o.step_length_m = -0.0;
  o.heel_strikes = 17;
  o.positive_work_J = 1.0 / 3.0;
  r.outcomes = {o, trial::TrialOutcome{}};
  const wire::Result s = wire::decode_result(wire::encode(r));
  EXPECT_TRUE(s.ok);
  ASSERT_EQ(s.outcomes.size(), 2u);
  const auto& p = s.outcomes[0];
  EXPECT_TRUE(same_bits(p.fitness_m, o.fitness_m));
  EXPECT_TRUE(std::isnan(p.cmt));
  EXPECT_TRUE(same_bits(p.step_length_m, -0.0));
  EXPECT_TRUE(same_bits(p.positive_work_J, o.positive_work_J));
  EXPECT_EQ(p.reason, trial::EndReason::hip_low);
  EXPECT_TRUE(p.fell);
  EXPECT_EQ(p.heel_strikes, 17);

  wire::Result e;
  e.ok = false;
  e.error = "trial 3: boom";
  e.count = 5;
  const wire::Result f = wire::decode_result(wire::encode(e));
  EXPECT_FALSE(f.ok);
  EXPECT_EQ(f.error, "trial 3: boom");
  EXPECT_EQ(f.count, 5u);
}

TEST(MpiWire, HandshakeMessagesRoundTrip) {
  EXPECT_EQ(wire::decode_hello(wire::encode(wire::Hello{"runs/x"})).descriptor, "runs/x");
  wire::Ready r;
  r.ok = false;
  r.error = "cannot open";
  r.build_hash = 0x0123456789abcdefull;
  r.input_hash = 42;
  r.threads = 8;
  r.pid = 31337;
  r.host = "node17";
  r.pid_space = "boot/pid:[1]";
  const wire::Ready s = wire::decode_ready(wire::encode(r));
  EXPECT_FALSE(s.ok);
  EXPECT_EQ(s.error, r.error);
  EXPECT_EQ(s.build_hash, r.build_hash);
  EXPECT_EQ(s.input_hash, 42u);
  EXPECT_EQ(s.threads, 8);
  EXPECT_EQ(s.pid, 31337);
  EXPECT_EQ(s.host, "node17");
  EXPECT_EQ(s.pid_space, r.pid_space);
  const wire::Verdict v = wire::decode_verdict(wire::encode(wire::Verdict{false, "why"}));
  EXPECT_FALSE(v.ok);
  EXPECT_EQ(v.reason, "why");
  EXPECT_EQ(wire::message_type(wire::encode_signal(wire::MessageType::shutdown)),
            wire::MessageType::shutdown);
}

TEST(MpiWire, MalformedMessagesThrow) {
  auto bytes = wire::encode(wire::Hello{"a long descriptor"});
  bytes.resize(bytes.size() - 3);
  EXPECT_THROW(wire::decode_hello(bytes), std::runtime_error);
  EXPECT_THROW(wire::decode_ready(wire::encode(wire::Hello{"x"})), std::runtime_error);
  auto extra = wire::encode(wire::Verdict{true, ""});
  extra.push_back('x');
  EXPECT_THROW(wire::decode_verdict(extra), std::runtime_error);
  EXPECT_THROW(wire::message_type({}), std::runtime_error);
}

TEST(MpiChunks, GuidedChunksCoverTheBatchAndShrink) {
  for (int fixed : {0, 1, 5}) {
    for (long long n : {1LL, 7LL, 150LL, 3000LL}) {
      // three ranks of 1, 2 and 4 threads taking chunks in turn
      const int threads[] = {1, 2, 4};
      long long next = 0, previous = n + 1;
      int turn = 0;
      while (next < n) {
        const int t = threads[turn++ % 3];
        const long long c = mpi::chunk_size(n - next, t, 7, fixed);
        ASSERT_GE(c, 1);
        ASSERT_LE(c, n - next);
        if (fixed > 0) EXPECT_EQ(c, std::min<long long>(fixed, n - next));
        else EXPECT_GE(c, std::min<long long>(t, n - next));
        if (fixed == 0 && t == 1) {
          EXPECT_LE(c, previous);  // a one-thread rank's chunks never grow
          previous = c;
        }
        next += c;
      }
      EXPECT_EQ(next, n);
    }
  }
  EXPECT_EQ(mpi::chunk_size(0, 4, 8, 0), 0);
  EXPECT_EQ(mpi::chunk_size(150, 1, 3, 0), 13);  // ceil(150 / 12)
}

TEST(MpiEvaluator, OneProcessGivesTheSerialOutcomes) {
  // ctest does not start the tests under mpirun: this process is rank 0 of 1
  EXPECT_EQ(mpi::rank(), 0);
  EXPECT_EQ(mpi::size(), 1);
  trial::TrialConfig cfg;
  cfg.time_cap_s = 2;
  const auto runner = trial::make_trial2d_runner(cfg);
  const auto genotypes = random_genotypes(4);
  std::vector<EvalTask> tasks;
  for (std::uint64_t i = 0; i < 8; ++i)
    tasks.push_back({&genotypes[i % 4], {5, i, 0, 0}, 3000, 0, 1.0, 2});
  std::vector<trial::TrialOutcome> serial(tasks.size()), dist(tasks.size());
  make_serial_evaluator(runner)->evaluate(tasks, serial);
  const auto ev = mpi::make_evaluator({runner, "test", 2}, {}, {});
  ev->evaluate(tasks, dist);
  EXPECT_EQ(ev->trials(), 8);
  for (std::size_t i = 0; i < tasks.size(); ++i) {
    EXPECT_TRUE(same_bits(serial[i].fitness_m, dist[i].fitness_m)) << i;
    EXPECT_TRUE(same_bits(serial[i].torque_cost_Nms, dist[i].torque_cost_Nms)) << i;
  }
}

TEST(MpiEvaluator, BuildFingerprintIsStable) {
  EXPECT_EQ(mpi::build_fingerprint(), mpi::build_fingerprint());
  EXPECT_NE(mpi::build_fingerprint(), fnv1a("lrwalk 0.1.0"));  // the binary is read
}

std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(MpiRun, TwoRanksWriteTheBytesOfTheSingleProcessEval) {
  if (!mpi::built_with_mpi()) GTEST_SKIP() << "built without MPI (LRWALK_MPI=OFF or MPI not found)";
  if (std::system("command -v mpirun > /dev/null 2>&1") != 0) GTEST_SKIP() << "no mpirun in PATH";
  const fs::path dir = fs::temp_directory_path() / ("lrwalk_mpi_test_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string walker = std::string(LRWALK_SOURCE_DIR) + "/tests/data/mpi_walker.yaml";
  const std::string args = "eval " + walker + " -n 6 --seed 4 -j 1 --set time_cap=2 --out ";
  const auto one = test_util::run_lrwalk(args + (dir / "one.csv").string());
  ASSERT_EQ(one.exit_code, 0) << one.output;
  const auto two = test_util::run_lrwalk(args + (dir / "two.csv").string(),
                                         "OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 "
                                         "mpirun --oversubscribe -np 2");
  ASSERT_EQ(two.exit_code, 0) << two.output;
  EXPECT_EQ(read_file(dir / "one.csv"), read_file(dir / "two.csv"));
  EXPECT_FALSE(read_file(dir / "one.csv").empty());
  fs::remove_all(dir);
}

}  // namespace
}  // namespace lrwalk::parallel
