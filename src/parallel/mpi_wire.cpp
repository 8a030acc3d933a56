#include "lrwalk/parallel/mpi_wire.hpp"

namespace lrwalk::parallel::wire {

// outcomes travel as their bytes (the same binary on every rank); a field added to TrialOutcome
// travels with them as long as the struct stays trivially copyable
static_assert(std::is_trivially_copyable_v<trial::TrialOutcome>,
              "TrialOutcome is sent between MPI ranks as bytes");
static_assert(std::is_trivially_copyable_v<WireTask>);
// a field added to EvalTask must be added to WireTask, to_wire and from_wire as well
static_assert(sizeof(EvalTask) == 80, "EvalTask changed: update WireTask, to_wire and from_wire");

namespace {

void expect(Reader& r, MessageType type) {
  const auto t = r.get<MessageType>();
  if (t != type)
    throw std::runtime_error("lrwalk MPI message of type " + std::to_string(static_cast<int>(t)) +
                             " where type " + std::to_string(static_cast<int>(type)) +
                             " was expected");
}

void expect_end(const Reader& r) {
  if (!r.at_end()) throw std::runtime_error("malformed lrwalk MPI message (trailing bytes)");
}

}  // namespace

MessageType message_type(std::span<const char> bytes) {
  if (bytes.empty()) throw std::runtime_error("empty lrwalk MPI message");
  return static_cast<MessageType>(static_cast<std::uint8_t>(bytes[0]));
}

std::vector<char> encode(const Hello& m) {
  return Writer(MessageType::hello).put_string(m.descriptor).take();
}

Hello decode_hello(std::span<const char> bytes) {
  Reader r(bytes);
  expect(r, MessageType::hello);
  Hello m;
  m.descriptor = r.get_string();
  expect_end(r);
  return m;
}

std::vector<char> encode(const Ready& m) {
  return Writer(MessageType::ready)
      .put(m.ok)
      .put_string(m.error)
      .put(m.build_hash)
      .put(m.input_hash)
      .put(m.threads)
      .put(m.pid)
      .put_string(m.host)
      .put_string(m.pid_space)
      .take();
}

Ready decode_ready(std::span<const char> bytes) {
  Reader r(bytes);
  expect(r, MessageType::ready);
  Ready m;
  m.ok = r.get<bool>();
  m.error = r.get_string();
  m.build_hash = r.get<std::uint64_t>();
  m.input_hash = r.get<std::uint64_t>();
  m.threads = r.get<std::int32_t>();
  m.pid = r.get<std::int64_t>();
  m.host = r.get_string();
  m.pid_space = r.get_string();
  expect_end(r);
  return m;
}

std::vector<char> encode(const Verdict& m) {
  return Writer(MessageType::verdict).put(m.ok).put_string(m.reason).take();
}

Verdict decode_verdict(std::span<const char> bytes) {
  Reader r(bytes);
  expect(r, MessageType::verdict);
  Verdict m;
  m.ok = r.get<bool>();
  m.reason = r.get_string();
  expect_end(r);
  return m;
}

std::vector<char> encode(const Work& m) {
  Writer w(MessageType::work);
  w.put(m.batch).put(m.begin).put(static_cast<std::uint64_t>(m.genotypes.size()));
  for (const auto& [id, text] : m.genotypes) w.put(id).put_string(text);
  w.put(static_cast<std::uint64_t>(m.tasks.size()));
  for (const auto& t : m.tasks) w.put(t);
  return w.take();
}

Work decode_work(std::span<const char> bytes) {
  Reader r(bytes);
  expect(r, MessageType::work);
  Work m;
  m.batch = r.get<std::uint64_t>();
  m.begin = r.get<std::uint64_t>();
  const auto genotypes = r.get<std::uint64_t>();
  for (std::uint64_t i = 0; i < genotypes; ++i) {
    const auto id = r.get<std::uint32_t>();
    m.genotypes.emplace_back(id, r.get_string());
  }
  const auto tasks = r.get<std::uint64_t>();
  if (tasks > bytes.size()) throw std::runtime_error("malformed lrwalk MPI message (task count)");
  m.tasks.reserve(tasks);
  for (std::uint64_t i = 0; i < tasks; ++i) m.tasks.push_back(r.get<WireTask>());
  expect_end(r);
  return m;
}

std::vector<char> encode(const Result& m) {
  Writer w(MessageType::result);
  w.put(m.batch).put(m.begin).put(m.count).put(m.ok).put_string(m.error);
  w.put(static_cast<std::uint64_t>(m.outcomes.size()));
  for (const auto& o : m.outcomes) w.put(o);
  return w.take();
}

Result decode_result(std::span<const char> bytes) {
  Reader r(bytes);
  expect(r, MessageType::result);
  Result m;
  m.batch = r.get<std::uint64_t>();
  m.begin = r.get<std::uint64_t>();
  m.count = r.get<std::uint64_t>();
  m.ok = r.get<bool>();
  m.error = r.get_string();
  const auto n = r.get<std::uint64_t>();
  if (n > bytes.size()) throw std::runtime_error("malformed lrwalk MPI message (outcome count)");
  m.outcomes.reserve(n);
  for (std::uint64_t i = 0; i < n; ++i) m.outcomes.push_back(r.get<trial::TrialOutcome>());
  expect_end(r);
  return m;
}

std::vector<char> encode_signal(MessageType type) { return Writer(type).take(); }

WireTask to_wire(const EvalTask& t, std::uint32_t genotype) {
  WireTask w;
  w.genotype = genotype;
  w.key_size = t.key_size;
  w.terrain = t.terrain;
  w.terrain_key = t.terrain_key;
  w.torque_budget_Nms = t.torque_budget_Nms;
  w.roughness = t.roughness;
  w.work_budget_J = t.work_budget_J;
  return w;
}

EvalTask from_wire(const WireTask& w, const control::Genotype* genotype) {
  EvalTask t;
  t.genotype = genotype;
  t.terrain_key = w.terrain_key;
  t.torque_budget_Nms = w.torque_budget_Nms;
  t.terrain = w.terrain;
  t.roughness = w.roughness;
  t.key_size = w.key_size;
  t.work_budget_J = w.work_budget_J;
  return t;
}

}  // namespace lrwalk::parallel::wire
