// Cross-checks of the fast dynamics (dynamics.cpp) against the textbook TMT reference
// (reference_tmt.cpp), and physics invariants: energy and momentum conservation, symmetry.
#include "lrwalk/model2d/reference_tmt.hpp"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "lrwalk/core/rng.hpp"
#include "lrwalk/model2d/dynamics.hpp"
#include "lrwalk/model2d/energy.hpp"
#include "lrwalk/model2d/integrator.hpp"
#include "lrwalk/model2d/joint_limits.hpp"

namespace lrwalk::model2d {
namespace {

// A pose near walking: hip about a leg length up, joints spread over (and somewhat beyond) the
// Table 2 ranges so that the soft limits engage in some samples.
Vec9 random_pose(Rng& rng) {
  Vec9 q;
  q[kX] = rng.uniform(-1.0, 1.0);
  q[kY] = rng.uniform(0.8, 1.0);
  q[kTorso] = rng.uniform(-0.4, 0.4);
  for (int side = 0; side < 2; ++side) {
    const int j = kHipL + 3 * side;
    q[j] = rng.uniform(-1.3, 1.3);        // hip limit +-pi/3
    q[j + 1] = rng.uniform(-1.9, 0.2);    // knee limit [-pi/2, 0]
    q[j + 2] = rng.uniform(-1.0, 1.0);    // ankle limit +-pi/4
  }
  return q;
}

Vec9 random_rates(Rng& rng, double scale) {
  Vec9 qd;
  qd[kX] = rng.uniform(-1.0, 1.0) * scale;
  qd[kY] = rng.uniform(-1.0, 1.0) * scale;
  for (int i = kTorso; i < kNumCoords; ++i) qd[i] = rng.uniform(-2.0, 2.0) * scale;
  return qd;
}

Joint6 random_torques(Rng& rng, double max_Nm) {
  Joint6 tau;
  for (int i = 0; i < kNumJoints; ++i) tau[i] = rng.uniform(-max_Nm, max_Nm);
  return tau;
}

std::array<PointForce, kNumContactPoints> no_contact_forces() {
  std::array<PointForce, kNumContactPoints> f;
  f.fill(PointForce::Zero());
  return f;
}

std::array<PointForce, kNumContactPoints> contact_forces_of(const DynamicsEval& ev) {
  std::array<PointForce, kNumContactPoints> f;
  for (int cp = 0; cp < kNumContactPoints; ++cp) f[cp] = ev.contacts[cp].force_N;
  return f;
}

// A straight ground line y = y0 + slope * x as a terrain profile over x in [-10, 10].
terrain::Profile sloped_profile(double slope, double y0_m) {
  std::vector<double> h;
  const double x0 = -10.0, dx = 0.25;
  for (int i = 0; i <= 80; ++i) h.push_back(y0_m + slope * (x0 + dx * i));
  return terrain::Profile(x0, dx, std::move(h));
}

// Ground under a state such that its deepest contact point penetrates by depth_m (vertically).
terrain::Profile ground_under(const Model2d& model, const Vec9& q, double slope, double depth_m) {
  const ReferenceContactKinematics ck = reference_contact_kinematics(model, q, Vec9::Zero());
  // the line y = slope x + c is above a point p when c > p.y - slope p.x; the deepest point is the
  // one with the smallest p.y - slope p.x
  double lowest = 1e9;
  for (const Vec2& p : ck.position_m) lowest = std::min(lowest, p.y() - slope * p.x());
  const double c = lowest + depth_m;
  if (slope == 0.0) return terrain::Profile::flat(c);
  return sloped_profile(slope, c);
}

// Prints a measured value to the test log.
void report(const std::string& what, double value) {
  std::printf("[ measured ] %s: %.3e\n", what.c_str(), value);
}

double relative_error(const Vec9& fast, const Vec9& ref) {
  return (fast - ref).norm() / (1.0 + ref.norm());
}

// Tolerance of the fast/reference comparisons, |qdd_fast - qdd_ref| / (1 + |qdd_ref|): both are
// exact to rounding (the worst case measured over all samples is about 1e-14).
constexpr double kAccelTol = 1e-10;

// ---- the reference against itself: jets against finite differences ------------------------------

TEST(ReferenceTmt, JacobianAndConvectiveTermMatchFiniteDifferences) {
  const Model2d model = make_model(Human2dParams{});
  Rng rng(StreamPurpose::test, {2012, 1});
  for (int trial = 0; trial < 20; ++trial) {
    const Vec9 q = random_pose(rng);
    const Vec9 qd = random_rates(rng, 3.0);
    const ReferenceTmt r = reference_tmt(model, q, qd, Joint6::Zero(), no_contact_forces());
    EXPECT_LE((r.body_coords - reference_body_coords(model, q)).norm(),
              1e-15 * r.body_coords.norm());
    // T by central differences: truncation ~h^2, rounding ~eps/h
    const double h = 1e-6;
    Mat21x9 T_fd;
    for (int j = 0; j < kNumCoords; ++j)
      T_fd.col(j) = (reference_body_coords(model, q + h * Vec9::Unit(j)) -
                     reference_body_coords(model, q - h * Vec9::Unit(j))) /
                    (2 * h);
    EXPECT_LE((T_fd - r.T).norm(), 1e-8) << "trial " << trial;
    // g = d^2/dt^2 x(q + t qd) by the second central difference along the unit direction
    const double speed = qd.norm();
    const Vec9 v = qd / speed;
    const double hg = 1e-4;
    const Vec21 g_fd = (reference_body_coords(model, q + hg * v) - 2.0 * r.body_coords +
                        reference_body_coords(model, q - hg * v)) /
                       (hg * hg) * (speed * speed);
    EXPECT_LE((g_fd - r.convective_acceleration).norm(), 1e-5 * speed * speed) << "trial " << trial;
  }
}

TEST(ReferenceTmt, ContactJacobianMatchesFiniteDifferences) {
  const Model2d model = make_model(Human2dParams{});
  Rng rng(StreamPurpose::test, {2012, 2});
  for (int trial = 0; trial < 20; ++trial) {
    const Vec9 q = random_pose(rng);
    const Vec9 qd = random_rates(rng, 3.0);
    const ReferenceContactKinematics ck = reference_contact_kinematics(model, q, qd);
    const double h = 1e-6;
    for (int j = 0; j < kNumCoords; ++j) {
      const auto plus = reference_contact_kinematics(model, q + h * Vec9::Unit(j), qd);
      const auto minus = reference_contact_kinematics(model, q - h * Vec9::Unit(j), qd);
      for (int cp = 0; cp < kNumContactPoints; ++cp)
        EXPECT_LE(((plus.position_m[cp] - minus.position_m[cp]) / (2 * h) - ck.jacobian[cp].col(j))
                      .norm(),
                  1e-8);
    }
    for (int cp = 0; cp < kNumContactPoints; ++cp)
      EXPECT_LE((ck.velocity_mps[cp] - ck.jacobian[cp] * qd).norm(), 1e-13);
  }
}

// The reference geometry against model.cpp's forward kinematics (a separate derivation of the same
// positions and velocities) and the kinetic energy 1/2 qd^T M_red qd against energy.cpp.
TEST(ReferenceTmt, MatchesForwardKinematicsAndKineticEnergy) {
  const Model2d model = make_model(Human2dParams{});
  Rng rng(StreamPurpose::test, {2012, 3});
  for (int trial = 0; trial < 20; ++trial) {
    const Vec9 q = random_pose(rng);
    const Vec9 qd = random_rates(rng, 3.0);
    const ReferenceTmt r = reference_tmt(model, q, qd, Joint6::Zero(), no_contact_forces());
    const Kinematics k = forward_kinematics(model, q, qd);
    const Vec21 xd = r.T * qd;
    for (int b = 0; b < 7; ++b) {
      EXPECT_NEAR(r.body_coords[3 * b], k.com[b].x(), 1e-14);
      EXPECT_NEAR(r.body_coords[3 * b + 1], k.com[b].y(), 1e-14);
      EXPECT_NEAR(r.body_coords[3 * b + 2], k.angle[b], 1e-14);
      EXPECT_NEAR(xd[3 * b], k.com_velocity[b].x(), 1e-13);
      EXPECT_NEAR(xd[3 * b + 1], k.com_velocity[b].y(), 1e-13);
      EXPECT_NEAR(xd[3 * b + 2], k.angular_velocity[b], 1e-13);
    }
    const ReferenceContactKinematics ck = reference_contact_kinematics(model, q, qd);
    for (int side = 0; side < 2; ++side) {
      EXPECT_LE((ck.position_m[2 * side] - k.heel[side]).norm(), 1e-14);
      EXPECT_LE((ck.position_m[2 * side + 1] - k.toe[side]).norm(), 1e-14);
    }
    const double kinetic = 0.5 * qd.dot(r.reduced_mass_matrix * qd);
    EXPECT_NEAR(kinetic, energy_momentum(model, q, qd).kinetic_J, 1e-12 * (1.0 + kinetic));
  }
}

// ---- mass matrix --------------------------------------------------------------------------------

TEST(ReferenceTmt, MassMatrixEqualsFastMassMatrix) {
  const Model2d model = make_model(Human2dParams{});
  Rng rng(StreamPurpose::test, {2012, 4});
  for (int trial = 0; trial < 200; ++trial) {
    const Vec9 q = random_pose(rng);
    const ReferenceTmt r =
        reference_tmt(model, q, Vec9::Zero(), Joint6::Zero(), no_contact_forces());
    const Mat9& M_ref = r.reduced_mass_matrix;
    const Mat9 M_fast = mass_matrix(model, q);
    EXPECT_LE((M_fast - M_ref).norm(), 1e-12 * M_ref.norm()) << "trial " << trial;
    EXPECT_LE((M_ref - M_ref.transpose()).norm(), 1e-14 * M_ref.norm());
    EXPECT_LE((M_fast - M_fast.transpose()).norm(), 1e-14 * M_fast.norm());
    const Eigen::SelfAdjointEigenSolver<Mat9> eig(M_ref);
    EXPECT_GT(eig.eigenvalues().minCoeff(), 0.0);
    EXPECT_EQ(M_fast.llt().info(), Eigen::Success);
  }
}

// ---- accelerations ------------------------------------------------------------------------------

// What a batch of comparisons covered, so that a test cannot pass by never touching the ground or
// never hitting a limit.
struct Coverage {
  int touching = 0, sliding = 0, sticking = 0, limits = 0;
};

// Random states under the given ground, contact anchors and actuator torques; the fast qdd against
// the reference fed with the fast code's joint and contact forces.
void compare_accelerations(double slope, bool with_ground, double implicit_dt_s,
                           std::uint64_t seed, Coverage& cov) {
  const Model2d model = make_model(Human2dParams{});
  Rng rng(StreamPurpose::test, {2012, 5, seed});
  double worst = 0.0;
  for (int trial = 0; trial < 300; ++trial) {
    const Vec9 q = random_pose(rng);
    const Vec9 qd = random_rates(rng, with_ground ? 0.7 : 3.0);
    const Joint6 tau = random_torques(rng, 80.0);
    const terrain::Profile ground = ground_under(model, q, slope, rng.uniform(0.0, 0.03));
    const ReferenceContactKinematics ck = reference_contact_kinematics(model, q, qd);
    // some points were already in contact, anchored near where they are now
    std::array<ContactPointState, kNumContactPoints> cs{};
    for (int cp = 0; cp < kNumContactPoints; ++cp) {
      cs[cp].in_contact = rng.bernoulli(0.7);
      cs[cp].anchor_x_m = ck.position_m[cp].x() + rng.uniform(-0.02, 0.02);
    }
    const auto cs_before = cs;
    DynamicsOptions opt;
    opt.joint_limits = true;
    opt.implicit_damping_dt_s = implicit_dt_s;
    DynamicsEval ev;
    evaluate_dynamics(model, with_ground ? &ground : nullptr, q, qd, tau, cs, false, opt, ev);
    for (int cp = 0; cp < kNumContactPoints; ++cp) {  // commit = false must not write
      EXPECT_EQ(cs[cp].in_contact, cs_before[cp].in_contact);
      EXPECT_EQ(cs[cp].anchor_x_m, cs_before[cp].anchor_x_m);
    }
    EXPECT_EQ(ev.limit_torque_Nm, joint_limit_torques(model.params, q, qd));
    if (ev.limit_torque_Nm.cwiseAbs().maxCoeff() > 0.0) ++cov.limits;

    const ReferenceTmt r =
        reference_tmt(model, q, qd, tau + ev.limit_torque_Nm, contact_forces_of(ev));
    Mat9 M = r.reduced_mass_matrix;
    if (with_ground) {
      for (int cp = 0; cp < kNumContactPoints; ++cp) {
        const ContactPointResult& c = ev.contacts[cp];
        // the fast contact kinematics equal the reference kinematics
        EXPECT_LE((c.position_m - ck.position_m[cp]).norm(), 1e-14) << kContactNames[cp];
        EXPECT_LE((c.velocity_mps - ck.velocity_mps[cp]).norm(), 1e-13) << kContactNames[cp];
        if (!c.touching) {
          EXPECT_EQ(c.force_N, Vec2::Zero());
          continue;
        }
        ++cov.touching;
        if (c.sliding) ++cov.sliding; else ++cov.sticking;
        // implicit dampers: M_red + dt c J_d^T J_d, J_d = d^T J (d the damper's direction)
        if (implicit_dt_s > 0.0) {
          const auto add = [&](const Vec2& d, double coeff) {
            const Eigen::Matrix<double, 1, kNumCoords> Jd = d.transpose() * ck.jacobian[cp];
            M += implicit_dt_s * coeff * Jd.transpose() * Jd;
          };
          if (c.normal_damping) add(c.normal, model.params.contact.c_Ns_per_m);
          if (c.tangential_damping) add(c.tangent, model.params.contact.ct_Ns_per_m);
        }
      }
    }
    const Vec9 qdd_ref = implicit_dt_s > 0.0 ? Vec9(M.ldlt().solve(r.rhs)) : r.qdd;
    const double err = relative_error(ev.qdd, qdd_ref);
    worst = std::max(worst, err);
    EXPECT_LE(err, kAccelTol) << "trial " << trial << "\nfast " << ev.qdd.transpose()
                              << "\nref  " << qdd_ref.transpose();
    if (implicit_dt_s > 0.0 && with_ground) {
      // the implicit term must matter where a damper is active, or this test checks nothing
      if ((M - r.reduced_mass_matrix).norm() > 0.0) {
        EXPECT_GT(relative_error(r.qdd, qdd_ref), 1e3 * kAccelTol);
      }
    }
  }
  report("worst relative qdd difference", worst);
}

TEST(ReferenceTmt, AccelerationsFreeWithLimits) {
  Coverage cov;
  compare_accelerations(0.0, false, 0.0, 1, cov);
  EXPECT_GT(cov.limits, 100);
}

TEST(ReferenceTmt, AccelerationsFlatGround) {
  Coverage cov;
  compare_accelerations(0.0, true, 0.0, 2, cov);
  EXPECT_GT(cov.touching, 300);
  EXPECT_GT(cov.sliding, 30);
  EXPECT_GT(cov.sticking, 30);
  EXPECT_GT(cov.limits, 100);
}

TEST(ReferenceTmt, AccelerationsSlopedGround) {
  for (const double slope : {0.15, -0.25}) {
    Coverage cov;
    compare_accelerations(slope, true, 0.0, slope > 0 ? 3 : 4, cov);
    EXPECT_GT(cov.touching, 300);
    EXPECT_GT(cov.sliding, 30);
    EXPECT_GT(cov.sticking, 30);
  }
}

TEST(ReferenceTmt, ImplicitContactDamping) {
  for (const double slope : {0.0, 0.2}) {
    for (const double dt : {2e-4, 1e-3}) {
      Coverage cov;
      compare_accelerations(slope, true, dt, slope > 0 ? 5 : 6, cov);
      EXPECT_GT(cov.touching, 300);
      EXPECT_GT(cov.sticking, 30);
    }
  }
}

// A body at rest under gravity alone falls as a whole: qdd = (0, -g, 0, ..., 0).
TEST(ReferenceTmt, FreeFallFromRest) {
  const Model2d model = make_model(Human2dParams{});
  Rng rng(StreamPurpose::test, {2012, 6});
  Vec9 expected = Vec9::Zero();
  expected[kY] = -model.params.gravity_mps2;
  for (int trial = 0; trial < 20; ++trial) {
    const Vec9 q = random_pose(rng);
    std::array<ContactPointState, kNumContactPoints> cs{};
    DynamicsOptions opt;
    opt.joint_limits = false;
    DynamicsEval ev;
    evaluate_dynamics(model, nullptr, q, Vec9::Zero(), Joint6::Zero(), cs, false, opt, ev);
    EXPECT_LE((ev.qdd - expected).norm(), 1e-11);
    const ReferenceTmt r =
        reference_tmt(model, q, Vec9::Zero(), Joint6::Zero(), no_contact_forces());
    EXPECT_LE((r.qdd - expected).norm(), 1e-11);
  }
}

// ---- energy and momentum ------------------------------------------------------------------------

Vec9 flight_q() {
  Vec9 q;
  q << 0.1, 1.5, 0.1, 0.3, -0.5, 0.2, -0.2, -0.1, -0.1;
  return q;
}
Vec9 flight_qd() {
  Vec9 qd;
  qd << 0.5, 0.2, 0.5, 2, -3, 1, -1, 1.5, -0.5;
  return qd;
}

double total_energy(const Model2d& model, const State2d& s) {
  const EnergyMomentum e = energy_momentum(model, s.q, s.qd);
  return e.kinetic_J + e.potential_J;
}

// Largest |E(t) - E(0)| / |E(0)| over a free flight of duration_s.
double max_energy_error(const Model2d& model, const IntegratorConfig& cfg, double duration_s) {
  State2d s;
  s.q = flight_q();
  s.qd = flight_qd();
  const double e0 = total_energy(model, s);
  const int steps = static_cast<int>(std::lround(duration_s / cfg.dt_s));
  double worst = 0.0;
  for (int i = 0; i < steps; ++i) {
    EXPECT_EQ(step(model, nullptr, s, Joint6::Zero(), cfg, false), StepStatus::ok);
    worst = std::max(worst, std::abs(total_energy(model, s) - e0) / std::abs(e0));
  }
  return worst;
}

TEST(Model2dEnergy, ConservedInFreeFlightRk4) {
  const Model2d model = make_model(Human2dParams{});
  IntegratorConfig cfg;
  cfg.method = IntegratorMethod::rk4;
  cfg.dt_s = 1e-4;
  const double err = max_energy_error(model, cfg, 1.0);
  report("rk4 dt 1e-4, 1 s: max relative energy error", err);
  EXPECT_LT(err, 1e-9);
}

TEST(Model2dEnergy, SemiImplicitEulerErrorIsSmallAndFirstOrder) {
  const Model2d model = make_model(Human2dParams{});
  IntegratorConfig cfg;  // the default: semi-implicit Euler, dt = 2e-4
  ASSERT_EQ(cfg.method, IntegratorMethod::semi_implicit_euler);
  ASSERT_EQ(cfg.dt_s, 2e-4);
  const double err_2e4 = max_energy_error(model, cfg, 1.0);
  cfg.dt_s = 1e-4;
  const double err_1e4 = max_energy_error(model, cfg, 1.0);
  report("semi-implicit Euler dt 2e-4, 1 s: max relative energy error", err_2e4);
  report("semi-implicit Euler dt 1e-4, 1 s: max relative energy error", err_1e4);
  // In free flight the centre of mass falls freely; semi-implicit Euler loses exactly
  // 1/2 m g^2 dt^2 per step on a falling point mass, i.e. 1/2 m g^2 dt t after time t: the error
  // here is that drift (the joint motion adds a bounded O(dt) oscillation).
  State2d s0;
  s0.q = flight_q();
  s0.qd = flight_qd();
  const double g = model.params.gravity_mps2;
  const double drift =
      0.5 * model.total_mass_kg * g * g * 2e-4 * 1.0 / std::abs(total_energy(model, s0));
  report("free-fall drift estimate 1/2 m g^2 dt t / E0 at dt 2e-4", drift);
  EXPECT_LT(err_2e4, 1e-3);
  EXPECT_GT(err_2e4, 0.8 * drift);
  EXPECT_LT(err_2e4, 1.2 * drift);
  const double ratio = err_2e4 / err_1e4;
  EXPECT_GE(ratio, 1.6) << err_2e4 << " " << err_1e4;
  EXPECT_LE(ratio, 2.5) << err_2e4 << " " << err_1e4;
}

// Without gravity the centre of mass drifts uniformly and only the joint motion is left to
// integrate: semi-implicit Euler's energy error is then that of the linkage alone, still first
// order.
TEST(Model2dEnergy, SemiImplicitEulerLinkageErrorIsFirstOrder) {
  Human2dParams params;
  params.gravity_mps2 = 0.0;
  const Model2d model = make_model(params);
  IntegratorConfig cfg;
  const double err_2e4 = max_energy_error(model, cfg, 1.0);
  cfg.dt_s = 1e-4;
  const double err_1e4 = max_energy_error(model, cfg, 1.0);
  report("zero gravity, semi-implicit Euler dt 2e-4: max relative energy error", err_2e4);
  report("zero gravity, semi-implicit Euler dt 1e-4: max relative energy error", err_1e4);
  EXPECT_LT(err_2e4, 5e-4);
  const double ratio = err_2e4 / err_1e4;
  EXPECT_GE(ratio, 1.6) << err_2e4 << " " << err_1e4;
  EXPECT_LE(ratio, 2.5) << err_2e4 << " " << err_1e4;
}

// Without gravity and ground, joint torques are internal: linear momentum and angular momentum
// about the centre of mass stay constant.
TEST(Model2dMomentum, ConservedUnderInternalTorques) {
  Human2dParams params;
  params.gravity_mps2 = 0.0;
  const Model2d model = make_model(params);
  Rng rng(StreamPurpose::test, {2012, 7});
  IntegratorConfig cfg;
  cfg.method = IntegratorMethod::rk4;
  cfg.dt_s = 1e-4;
  for (int trial = 0; trial < 3; ++trial) {
    Joint6 tau;
    for (int side = 0; side < 2; ++side) {
      tau[3 * side] = rng.uniform(-10.0, 10.0);
      tau[3 * side + 1] = rng.uniform(-10.0, 10.0);
      tau[3 * side + 2] = rng.uniform(-0.5, 0.5);
    }
    State2d s;
    s.q = flight_q();
    s.qd = flight_qd();
    const EnergyMomentum e0 = energy_momentum(model, s.q, s.qd);
    double worst_p = 0.0, worst_l = 0.0;
    for (int i = 0; i < 5000; ++i) {
      ASSERT_EQ(step(model, nullptr, s, tau, cfg, false), StepStatus::ok);
      const EnergyMomentum e = energy_momentum(model, s.q, s.qd);
      worst_p = std::max(worst_p, (e.momentum_kgmps - e0.momentum_kgmps).norm());
      worst_l = std::max(worst_l,
                         std::abs(e.angular_momentum_com_kgm2ps - e0.angular_momentum_com_kgm2ps));
    }
    report("momentum drift (kg m/s)", worst_p);
    report("angular momentum drift (kg m^2/s)", worst_l);
    // the motion is not trivial: the joints moved
    EXPECT_GT((s.q - flight_q()).tail<6>().norm(), 0.5);
    EXPECT_LE(worst_p, 1e-9 * (1.0 + e0.momentum_kgmps.norm())) << "trial " << trial;
    EXPECT_LE(worst_l, 1e-9 * (1.0 + std::abs(e0.angular_momentum_com_kgm2ps)))
        << "trial " << trial;
  }
}

// ---- symmetry -----------------------------------------------------------------------------------

Vec9 swap_legs(const Vec9& v) {
  Vec9 w = v;
  w.segment<3>(kHipL) = v.segment<3>(kHipR);
  w.segment<3>(kHipR) = v.segment<3>(kHipL);
  return w;
}

TEST(Model2dSymmetry, EqualLegsGiveEqualAccelerations) {
  const Model2d model = make_model(Human2dParams{});
  Rng rng(StreamPurpose::test, {2012, 8});
  for (int trial = 0; trial < 50; ++trial) {
    Vec9 q = random_pose(rng), qd = random_rates(rng, 0.7);
    q.segment<3>(kHipR) = q.segment<3>(kHipL);
    qd.segment<3>(kHipR) = qd.segment<3>(kHipL);
    Joint6 tau = random_torques(rng, 80.0);
    tau.tail<3>() = tau.head<3>();
    const terrain::Profile ground = ground_under(model, q, 0.0, 0.01);
    std::array<ContactPointState, kNumContactPoints> cs{};
    cs[kHeelL] = cs[kHeelR] = {true, q[kX] + rng.uniform(-0.05, 0.05)};
    cs[kToeL] = cs[kToeR] = {rng.bernoulli(0.5), q[kX] + rng.uniform(-0.05, 0.25)};
    DynamicsEval ev;
    evaluate_dynamics(model, &ground, q, qd, tau, cs, false, DynamicsOptions{}, ev);
    EXPECT_TRUE(ev.contacts[kHeelL].touching || ev.contacts[kToeL].touching);
    const double scale = 1.0 + ev.qdd.norm();
    EXPECT_LE((ev.qdd.segment<3>(kHipL) - ev.qdd.segment<3>(kHipR)).norm(), 1e-12 * scale);
    const ReferenceTmt r =
        reference_tmt(model, q, qd, tau + ev.limit_torque_Nm, contact_forces_of(ev));
    EXPECT_LE((r.qdd.segment<3>(kHipL) - r.qdd.segment<3>(kHipR)).norm(), 1e-11 * scale);
  }
}

// Relabelling the legs relabels the accelerations (and nothing else changes).
TEST(Model2dSymmetry, SwappingLegsSwapsAccelerations) {
  const Model2d model = make_model(Human2dParams{});
  Rng rng(StreamPurpose::test, {2012, 9});
  for (int trial = 0; trial < 50; ++trial) {
    const Vec9 q = random_pose(rng), qd = random_rates(rng, 0.7);
    const Joint6 tau = random_torques(rng, 80.0);
    const terrain::Profile ground = ground_under(model, q, 0.1, 0.02);
    std::array<ContactPointState, kNumContactPoints> cs{};
    for (auto& c : cs) c = {rng.bernoulli(0.7), q[kX] + rng.uniform(-0.2, 0.3)};
    DynamicsEval ev, ev_swapped;
    evaluate_dynamics(model, &ground, q, qd, tau, cs, false, DynamicsOptions{}, ev);
    std::array<ContactPointState, kNumContactPoints> cs_swapped = {cs[kHeelR], cs[kToeR],
                                                                   cs[kHeelL], cs[kToeL]};
    Joint6 tau_swapped;
    tau_swapped << tau.tail<3>(), tau.head<3>();
    evaluate_dynamics(model, &ground, swap_legs(q), swap_legs(qd), tau_swapped, cs_swapped, false,
                      DynamicsOptions{}, ev_swapped);
    EXPECT_LE((swap_legs(ev_swapped.qdd) - ev.qdd).norm(), 1e-12 * (1.0 + ev.qdd.norm()));
  }
}

}  // namespace
}  // namespace lrwalk::model2d
