// The 3D Flame model in ODE (docs/MODEL3D.md): contact spring-damper equivalence, heightfield
// mapping, ankle roll spring, shared hip adduction, standing, sign conventions, start pose,
// divergence, parameters and parallel determinism.
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <cstring>
#include <numbers>
#include <random>
#include <vector>

#include <Eigen/Geometry>

#include "lrwalk/model3d/flame.hpp"
#include "lrwalk/model3d/ground.hpp"

namespace {
using namespace lrwalk;
using namespace lrwalk::model3d;

const std::string kSource = LRWALK_SOURCE_DIR;

// a grid from (x0, y0) with heights f(x, y)
template <class F>
terrain::Heightfield make_field(double x0, double y0, int nx, int ny, double s, F f) {
  terrain::Heightfield h;
  h.spacing_m = s;
  h.nx = nx;
  h.ny = ny;
  h.x0_m = x0;
  h.y0_m = y0;
  h.z_m.resize(static_cast<std::size_t>(nx * ny));
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) h.z_m[static_cast<std::size_t>(i + nx * j)] = f(x0 + i * s, y0 + j * s);
  return h;
}
terrain::Heightfield flat_field(double z = 0.0) {
  return make_field(-1.0, -1.0, 41, 21, 0.1, [z](double, double) { return z; });
}

// the fast path (docs/MODEL3D.md "Speed"; the default) and the original path
FlameParams fast_params() {
  FlameParams p;
  p.grid_contact = p.one_body_pelvis = true;
  return p;
}
FlameParams current_params() {
  FlameParams p;
  p.grid_contact = p.one_body_pelvis = false;
  return p;
}

// both feet flat side by side, everything straight
StartPose standing_pose() {
  StartPose p;
  p.left_stance = true;
  return p;
}
// left stance, right leg swinging forward with the foot in the air
StartPose swinging_pose() {
  StartPose p;
  p.left_stance = true;
  p.torso_pitch_rad = 0.05;
  p.stance_hip_rad = -0.25;
  p.stance_knee_rad = 0.0;
  p.stance_ankle_rad = 0.2;
  p.swing_hip_rad = 0.3;
  p.swing_knee_rad = -0.8;
  p.swing_ankle_rad = 0.3;
  p.stance_rate_radps = 0.8;
  p.swing_hip_rate_radps = 1.5;
  return p;
}

std::array<double, kNumActuators> joint_angles(const Readout& r) {
  return {r.hip_add, r.hip[0], r.knee[0], r.ankle[0], r.hip[1], r.knee[1], r.ankle[1]};
}
std::array<double, kNumActuators> joint_rates(const Readout& r) {
  return {r.hip_add_rate, r.hip_rate[0], r.knee_rate[0], r.ankle_rate[0],
          r.hip_rate[1], r.knee_rate[1], r.ankle_rate[1]};
}
// PD about target angles
Torque7 hold(const Readout& r, const std::array<double, kNumActuators>& target, double kp, double kd) {
  const auto q = joint_angles(r), qd = joint_rates(r);
  Torque7 tau{};
  for (int i = 0; i < kNumActuators; ++i) tau[i] = kp * (target[i] - q[i]) - kd * qd[i];
  return tau;
}

// ---- a plain box on the ground through the model's contact functions ------------------------
struct BoxOnGround {
  dWorldID world;
  dSpaceID space;
  dJointGroupID group;
  std::unique_ptr<OdeGround> ground;
  dBodyID body;
  std::vector<dGeomID> spheres;
  double k, c, dt = 0.001;
  BoxOnGround(double mass, double z0, double radius, double k_sphere, double c_sphere,
              const terrain::Heightfield& field)
      : k(k_sphere), c(c_sphere) {
    ode_thread_init();
    world = dWorldCreate();
    FlameParams p;
    configure_world(world, p);
    space = dSimpleSpaceCreate(nullptr);
    dSpaceSetCleanup(space, 0);
    group = dJointGroupCreate(0);
    ground = std::make_unique<OdeGround>(space, field);
    body = dBodyCreate(world);
    dMass m;
    dMassSetBoxTotal(&m, mass, 0.2, 0.1, 0.02);
    dBodySetMass(body, &m);
    dBodySetPosition(body, 0.3, 0.1, z0);
    // spheres at the corners, their bottoms 0.01 below the body origin
    for (double x : {-0.1, 0.1})
      for (double y : {-0.05, 0.05}) {
        dGeomID g = dCreateSphere(nullptr, radius);
        dGeomSetBody(g, body);
        dGeomSetOffsetPosition(g, x, y, -0.01 + radius);
        spheres.push_back(g);
      }
  }
  ~BoxOnGround() {
    dJointGroupDestroy(group);
    for (dGeomID g : spheres) dGeomDestroy(g);
    ground.reset();
    dSpaceDestroy(space);
    dWorldDestroy(world);
  }
  void step() {
    for (dGeomID g : spheres) {
      dContactGeom cg;
      if (!deepest_contact(g, ground->geom(), cg)) continue;
      const dContact ct = soft_contact(cg, k, c, 1.2, dt);
      dJointID j = dJointCreateContact(world, group, &ct);
      dJointAttach(j, dGeomGetBody(cg.g1), dGeomGetBody(cg.g2));
    }
    dWorldStep(world, dt);
    dJointGroupEmpty(group);
  }
  double sole_z() const { return dBodyGetPosition(body)[2] - 0.01; }
};

TEST(Model3dContact, ErpCfmAreTheSpringAndDamper) {
  const SoftRow r = soft_row(50000, 2500, 0.001);
  EXPECT_NEAR(r.erp, 50.0 / 2550.0, 1e-15);
  EXPECT_NEAR(r.cfm, 1.0 / 2550.0, 1e-15);
}

TEST(Model3dContact, BoxRestingSinksByWeightOverStiffness) {
  // four spheres with half a 2D point's spring each, as a flat foot: k_total = 2 x 50000 N/m
  const double mass = 10.0, ks = 25000, cs = 1250;
  BoxOnGround box(mass, 0.01, 0.005, ks, cs, flat_field(0.0));
  for (int i = 0; i < 2000; ++i) box.step();
  const double sink = -box.sole_z();
  const double expected = mass * 9.81 / (4 * ks);  // 0.981 mm
  EXPECT_NEAR(sink, expected, 0.01 * expected) << "sink " << sink;
  EXPECT_NEAR(dBodyGetLinearVel(box.body)[2], 0.0, 1e-6);
}

// A dropped box follows the one-sided spring-damper m z'' = -m g + max(0, K d + C d'),
// d = penetration (integrated here with a fine explicit step).
TEST(Model3dContact, DroppedBoxFollowsTheSpringDamper) {
  const double mass = 20.0, ks = 2500, cs = 125;  // K = 1e4 N/m, C = 500 N s/m: zeta 0.56
  const double K = 4 * ks, C = 4 * cs, g = 9.81, drop = 0.02;
  BoxOnGround box(mass, drop + 0.01, 0.05, ks, cs, flat_field(0.0));
  std::vector<double> ode, ref;
  double z = drop, v = 0.0;
  const int sub = 100;
  for (int i = 0; i < 800; ++i) {
    box.step();
    ode.push_back(box.sole_z());
    for (int k = 0; k < sub; ++k) {
      const double h = 0.001 / sub, d = -z, dd = -v;
      const double f = d > 0 ? std::max(0.0, K * d + C * dd) : 0.0;
      v += h * (f / mass - g);
      z += h * v;
    }
    ref.push_back(z);
  }
  double peak = 0, err = 0;
  for (std::size_t i = 0; i < ref.size(); ++i) {
    peak = std::max(peak, -ref[i]);
    err = std::max(err, std::abs(ode[i] - ref[i]));
  }
  const double static_sink = mass * g / K;
  EXPECT_GT(peak, 1.2 * static_sink);  // a real overshoot: the damper is what limits it
  EXPECT_LT(err, 0.05 * peak) << "max deviation " << err << " of peak penetration " << peak;
  EXPECT_NEAR(-ode.back(), static_sink, 0.02 * static_sink);
}

TEST(Model3dGround, SphereRestsAtHeightfieldHeight) {
  // sloped in x and y (so a flipped or shifted mapping shows) with gentle bumps
  const auto f = [](double x, double y) {
    return 0.05 * x + 0.1 * y + 0.02 * std::sin(3 * x) * std::cos(2 * y);
  };
  const terrain::Heightfield field = make_field(-1.0, -0.8, 41, 19, 0.1, f);
  ode_thread_init();
  const double radius = 0.01, mass = 0.5, k = 1e6, c = 2e3;
  const std::array<std::array<double, 2>, 5> where{
      {{0.13, -0.37}, {1.77, 0.61}, {-0.55, 0.2}, {2.3, -0.7}, {0.0, 0.0}}};
  for (const auto& [x, y] : where) {
    dWorldID world = dWorldCreate();
    configure_world(world, FlameParams{});
    dSpaceID space = dSimpleSpaceCreate(nullptr);
    dSpaceSetCleanup(space, 0);
    dJointGroupID group = dJointGroupCreate(0);
    {
      OdeGround ground(space, field);
      dBodyID b = dBodyCreate(world);
      dMass m;
      dMassSetSphereTotal(&m, mass, radius);
      dBodySetMass(b, &m);
      dBodySetPosition(b, x, y, field.height(x, y) + radius + 0.01);
      // a vertical slider keeps (x, y): the sphere cannot roll down the slope
      dJointID slider = dJointCreateSlider(world, nullptr);
      dJointAttach(slider, b, nullptr);
      dJointSetSliderAxis(slider, 0, 0, 1);
      dGeomID g = dCreateSphere(nullptr, radius);
      dGeomSetBody(g, b);
      for (int i = 0; i < 1000; ++i) {
        dContactGeom cg;
        if (deepest_contact(g, ground.geom(), cg)) {
          const dContact ct = soft_contact(cg, k, c, 0.0, 0.001);
          dJointID j = dJointCreateContact(world, group, &ct);
          dJointAttach(j, dGeomGetBody(cg.g1), dGeomGetBody(cg.g2));
        }
        dWorldStep(world, 0.001);
        dJointGroupEmpty(group);
      }
      // centre above a plane of slope angle a: height + r / cos a (a from the surface gradient)
      const double e = 1e-5;
      const double gx = (field.height(x + e, y) - field.height(x - e, y)) / (2 * e);
      const double gy = (field.height(x, y + e) - field.height(x, y - e)) / (2 * e);
      const double expected = field.height(x, y) + radius * std::sqrt(1 + gx * gx + gy * gy);
      EXPECT_NEAR(dBodyGetPosition(b)[2], expected, 1e-3) << "at " << x << ", " << y;
      dGeomDestroy(g);
    }
    dJointGroupDestroy(group);
    dSpaceDestroy(space);
    dWorldDestroy(world);
  }
}

TEST(Model3dAnkleRoll, StaticDeflectionIsTorqueOverStiffness) {
  FlameParams p;
  p.gravity_mps2 = 0.0;
  ode_thread_init();
  StartPose s = swinging_pose();
  s.stance_rate_radps = s.swing_hip_rate_radps = 0.0;
  s.swing_ankle_rad = 0.45;  // the swing foot level: its roll axis along world x
  // the grid lies far ahead (x >= 5 m): no contacts, the walker floats
  FlameWorld w(p, make_field(5.0, -1.0, 5, 5, 0.1, [](double, double) { return 0.0; }), s);
  const double tau = 3.0;  // on the right (swing) foot about +x, the reaction on its shank
  double mean = 0;
  int n = 0;
  for (int i = 0; i < 1500; ++i) {
    w.add_external_torque(kFootR, {tau, 0, 0});
    w.add_external_torque(kShankR, {-tau, 0, 0});
    ASSERT_EQ(w.step(Torque7{}), StepStatus::ok);
    if (i >= 500) {
      mean += w.readout().ankle_roll[1];
      ++n;
    }
  }
  mean /= n;
  EXPECT_NEAR(mean, tau / p.ankle_roll.k_Nm_per_rad, 0.02 * tau / p.ankle_roll.k_Nm_per_rad);
  EXPECT_NEAR(w.readout().ankle_roll[0], 0.0, 1e-3);
}

// angle of the rotation between two unit quaternions (w, x, y, z), and its axis component
Eigen::Quaterniond quat(const Eigen::Vector4d& q) { return {q[0], q[1], q[2], q[3]}; }

// (on the original path's two welded hip links; the one-body pelvis shares one angle by build)
TEST(Model3dHipAdduction, BothLegsShareOneAngle) {
  ode_thread_init();
  FlameWorld w(current_params(), flat_field(), standing_pose());
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-4.0, 4.0);
  Torque7 tau{};
  std::array<Vec3, kNumBodies> pos;
  std::array<Eigen::Vector4d, kNumBodies> q;
  double worst_rel = 0, worst_add = 0, worst_gap = 0;
  const double half = 0.5 * FlameParams{}.pelvis_width_m;
  int steps = 0;
  for (int i = 0; i < 1500; ++i) {
    if (i % 50 == 0)
      for (double& t : tau) t = u(rng);
    if (w.step(tau) != StepStatus::ok) break;
    ++steps;
    w.body_poses(pos, q);
    const Eigen::Quaterniond qt = quat(q[kTorso]), ql = quat(q[kHipLinkL]), qr = quat(q[kHipLinkR]);
    worst_rel = std::max(worst_rel, Eigen::AngleAxisd(ql.conjugate() * qr).angle());
    worst_gap = std::max(worst_gap, std::abs((pos[kHipLinkL] - pos[kHipLinkR]).norm() - half));
    // each hip link relative to the torso: a rotation about x by the hip adduction angle
    for (const auto& qh : {ql, qr}) {
      const Eigen::Quaterniond want(Eigen::AngleAxisd(w.readout().hip_add, Vec3::UnitX()));
      worst_add = std::max(worst_add, Eigen::AngleAxisd(want.conjugate() * (qt.conjugate() * qh)).angle());
    }
  }
  EXPECT_GT(steps, 500);
  // left and right hip links keep their relative orientation and spacing (the weld), so both legs
  // have one adduction angle relative to the torso; that rotation is about x by hip_add up to the
  // hinge's own constraint error
  EXPECT_LT(worst_rel, 1e-6);
  EXPECT_LT(worst_gap, 2e-5);
  EXPECT_LT(worst_add, 1e-3);
}

// on the current path and on the fast path
TEST(Model3dStanding, DoubleStanceHoldsItsWeight) {
  for (const FlameParams& p : {current_params(), fast_params()}) {
    SCOPED_TRACE(p.grid_contact ? "fast path" : "current path");
    ode_thread_init();
    FlameWorld w(p, flat_field(), standing_pose());
    EXPECT_NEAR(w.total_mass_kg(), p.total_mass_kg(), 1e-12);
    EXPECT_NEAR(p.total_mass_kg(), 10.976, 1e-9);
    EXPECT_NEAR(p.leg_length_m(), 0.65, 1e-12);
    EXPECT_NEAR(w.readout().hip_position.z(), p.leg_length_m(), 1e-9);
    const double z0 = w.readout().com.z();
    const std::array<double, kNumActuators> target{};
    for (int i = 0; i < 3000; ++i) ASSERT_EQ(w.step(hold(w.readout(), target, 100, 2)), StepStatus::ok) << i;
    const Readout& r = w.readout();
    const double weight = p.total_mass_kg() * p.gravity_mps2;
    EXPECT_NEAR(r.ground_force_N.z(), weight, 0.005 * weight);
    EXPECT_NEAR(r.ground_force_N.x(), 0.0, 0.01 * weight);
    EXPECT_NEAR(r.ground_force_N.y(), 0.0, 0.01 * weight);
    for (bool t : r.touching) EXPECT_TRUE(t);
    // sinks by about the weight over the eight spheres' stiffness, stays upright
    EXPECT_NEAR(z0 - r.com.z(), weight / (4 * p.contact.k_N_per_m), 3e-4);
    EXPECT_NEAR(r.torso_pitch, 0.0, 0.01);
    EXPECT_NEAR(r.torso_roll, 0.0, 0.01);
    EXPECT_GT(r.body_clearance_m, 0.03);
  }
}

// Sign conventions on the walker with gravity off: a positive torque on each actuator increases
// its angle, and the angles mean what docs/MODEL3D.md says in the world frame.
TEST(Model3dSigns, PositiveTorqueIncreasesAngle) {
  FlameParams p;
  p.gravity_mps2 = 0.0;
  ode_thread_init();
  for (int a = 0; a < kNumActuators; ++a) {
    // right leg swinging (in the air): test the right side and the adduction
    if (a == kHipL || a == kKneeL || a == kAnkleL) continue;
    FlameWorld w(p, flat_field(), swinging_pose());
    StartPose still = swinging_pose();
    const auto q0 = joint_angles(w.readout());
    Torque7 tau{};
    tau[a] = 0.5;
    for (int i = 0; i < 30; ++i) ASSERT_EQ(w.step(tau), StepStatus::ok);
    const auto q1 = joint_angles(w.readout());
    const auto qd = joint_rates(w.readout());
    // the start rates (stance rotation, swing hip rate) are subtracted via a torque-free twin
    FlameWorld twin(p, flat_field(), still);
    for (int i = 0; i < 30; ++i) ASSERT_EQ(twin.step(Torque7{}), StepStatus::ok);
    const auto q2 = joint_angles(twin.readout());
    const auto qd2 = joint_rates(twin.readout());
    EXPECT_GT(q1[a] - q2[a], 1e-4) << "actuator " << a << " from " << q0[a];
    EXPECT_GT(qd[a] - qd2[a], 1e-3) << "actuator " << a;
  }
}

TEST(Model3dSigns, AnglesMeanWhatTheDocsSay) {
  FlameParams p;
  p.gravity_mps2 = 0.0;
  ode_thread_init();
  StartPose s;
  s.left_stance = true;
  s.torso_pitch_rad = 0.2;    // leaning back
  s.swing_hip_rad = 0.4;      // right thigh forward
  s.swing_knee_rad = -0.5;    // flexed
  s.swing_ankle_rad = 0.3;    // toe up
  s.stance_ankle_rad = -0.2;  // keeps the stance foot flat
  s.hip_add_rad = 0.1;        // both legs toward +y relative to the torso
  FlameWorld w(p, flat_field(), s);
  std::array<Vec3, kNumBodies> pos;
  std::array<Eigen::Vector4d, kNumBodies> q;
  w.body_poses(pos, q);
  const Readout& r = w.readout();
  // torso leaning back: its centre of mass behind the pelvis centre
  EXPECT_LT(pos[kTorso].x(), r.hip_position.x() - 0.01);
  // right thigh forward of the pelvis; the shank pitched back relative to it (knee flexed)
  EXPECT_GT(r.knee_position[1].x(), r.hip_position.x() + 0.05);
  const Eigen::Matrix3d Rf = quat(q[kFootR]).toRotationMatrix();
  const Eigen::Matrix3d Rs = quat(q[kShankR]).toRotationMatrix();
  // shank absolute pitch = 0.2 + 0.4 - 0.5 = 0.1 (ankle ahead of the knee), foot 0.4: toe up
  EXPECT_GT(r.ankle_position[1].x(), r.knee_position[1].x());
  EXPECT_GT(Rf(2, 0), 0.3);                 // the foot's forward axis points up
  EXPECT_NEAR(std::asin(Rs(2, 0)), 0.1, 1e-9);
  // torso rolled by -hip_add (legs in vertical planes): top of the torso toward +y, legs
  // relative to the torso toward +y
  EXPECT_NEAR(r.torso_roll, -0.1, 1e-9);
  const Eigen::Matrix3d Rt = quat(q[kTorso]).toRotationMatrix();
  EXPECT_GT(Rt(1, 2), 0.05);
  // a positive ankle roll torque on the floating swing foot rolls its +y edge up
  w.add_external_torque(kFootR, {0.5, 0, 0});
  w.add_external_torque(kShankR, {-0.5, 0, 0});
  ASSERT_EQ(w.step(Torque7{}), StepStatus::ok);
  EXPECT_GT(w.readout().ankle_roll[1], 0.0);
  EXPECT_GT(w.readout().ankle_roll_rate[1], 0.0);
}

TEST(Model3dStartPose, AnglesAndRatesReadBack) {
  ode_thread_init();
  StartPose s = swinging_pose();
  s.hip_x_m = 0.4;
  s.hip_y_m = -0.1;
  s.hip_add_rad = 0.05;
  for (bool left : {true, false}) {
    s.left_stance = left;
    const int st = left ? 0 : 1, sw = 1 - st;
    FlameWorld w(FlameParams{}, flat_field(0.1), s);
    const Readout& r = w.readout();
    const double e = 1e-9;
    EXPECT_NEAR(r.torso_pitch, s.torso_pitch_rad, e);
    EXPECT_NEAR(r.torso_roll, -s.hip_add_rad, e);
    EXPECT_NEAR(r.torso_yaw, 0.0, e);
    EXPECT_NEAR(r.hip_add, s.hip_add_rad, e);
    EXPECT_NEAR(r.hip[st], s.stance_hip_rad, e);
    EXPECT_NEAR(r.knee[st], s.stance_knee_rad, e);
    EXPECT_NEAR(r.ankle[st], s.stance_ankle_rad, e);
    EXPECT_NEAR(r.hip[sw], s.swing_hip_rad, e);
    EXPECT_NEAR(r.knee[sw], s.swing_knee_rad, e);
    EXPECT_NEAR(r.ankle[sw], s.swing_ankle_rad, e);
    EXPECT_NEAR(r.ankle_roll[0], 0.0, e);
    EXPECT_NEAR(r.ankle_roll[1], 0.0, e);
    EXPECT_NEAR(r.thigh_pitch[st], s.torso_pitch_rad + s.stance_hip_rad, e);
    EXPECT_NEAR(r.thigh_pitch[sw], s.torso_pitch_rad + s.swing_hip_rad, e);
    // rates: everything above the resting stance foot turns at stance_rate
    EXPECT_NEAR(r.torso_pitch_rate, s.stance_rate_radps, e);
    EXPECT_NEAR(r.torso_roll_rate, 0.0, e);
    EXPECT_NEAR(r.ankle_rate[st], -s.stance_rate_radps, e);
    EXPECT_NEAR(r.hip_rate[st], 0.0, e);
    EXPECT_NEAR(r.hip_rate[sw], s.swing_hip_rate_radps, e);
    EXPECT_NEAR(r.knee_rate[sw], 0.0, e);
    EXPECT_NEAR(r.thigh_pitch_rate[sw], s.stance_rate_radps + s.swing_hip_rate_radps, e);
    EXPECT_NEAR(r.hip_position.x(), s.hip_x_m, e);
    EXPECT_NEAR(r.hip_position.y(), s.hip_y_m, e);
    // the stance sole on the ground (flat foot: its four spheres at height 0.1), swing in the air
    const FlameParams p;
    EXPECT_NEAR(r.ankle_position[st].z(), 0.1 + p.foot.ankle_height_m, e);
    EXPECT_GT(w.start_swing_clearance_m(), 0.01);
    EXPECT_GT(r.ankle_position[st].y() - r.ankle_position[sw].y(), left ? 0.1 : -1.0);
    EXPECT_LT(r.ankle_position[st].y() - r.ankle_position[sw].y(), left ? 1.0 : -0.1);
  }
}

TEST(Model3dLimits, SoftLimitOvershootIsBelowOneDegree) {
  FlameParams p;
  p.gravity_mps2 = 0.0;
  ode_thread_init();
  StartPose s = swinging_pose();
  s.stance_rate_radps = s.swing_hip_rate_radps = 0.0;
  s.swing_knee_rad = -0.1;
  FlameWorld w(p, flat_field(), s);
  // drive the swing knee into hyperextension with 10 N m from 0.1 rad short of the limit
  Torque7 tau{};
  tau[kKneeR] = 10.0;
  double worst = -1;
  for (int i = 0; i < 600; ++i) {
    ASSERT_EQ(w.step(tau), StepStatus::ok);
    worst = std::max(worst, w.readout().knee[1]);
  }
  EXPECT_GT(worst, 0.0);  // the limit is soft
  EXPECT_LT(worst, std::numbers::pi / 180);
  // at rest against the stop: the static deflection tau / k
  EXPECT_NEAR(w.readout().knee[1], 10.0 / p.knee_limit.k_Nm_per_rad, 2e-4);
}

TEST(Model3dDivergence, AbsurdTorqueIsDivergedNotACrash) {
  ode_thread_init();
  FlameWorld w(FlameParams{}, flat_field(), swinging_pose());
  Torque7 tau{};
  tau[kAnkleR] = 1e7;
  StepStatus s = StepStatus::ok;
  for (int i = 0; i < 100 && s == StepStatus::ok; ++i) s = w.step(tau);
  EXPECT_EQ(s, StepStatus::diverged);
  EXPECT_EQ(w.step(Torque7{}), StepStatus::diverged);  // stays diverged
  Torque7 nan{};
  nan[0] = std::nan("");
  FlameWorld w2(FlameParams{}, flat_field(), swinging_pose());
  EXPECT_EQ(w2.step(nan), StepStatus::diverged);
}

// ---- the fast path (FlameParams::grid_contact, one_body_pelvis) ---------------------------------

// The closed-form sphere-vs-grid contact is ODE's heightfield contact: on a bumpy, sloped field,
// for spheres pressed up to 4 mm into the ground (or held up to 4 mm above it) at random places,
// the same depth, normal and position to 1e-12 inside a face; on a cell edge or diagonal (where
// two faces touch the sphere) the same depth to 5e-5 m, and over a convex edge, where ODE's
// face test finds nothing, a contact on the face under the centre.
TEST(Model3dFastPath, GridContactIsOdesHeightfieldContact) {
  const auto f = [](double x, double y) {
    return 0.03 * x - 0.02 * y + 0.015 * std::sin(7 * x) * std::cos(5 * y);
  };
  const terrain::Heightfield field = make_field(-1.0, -0.8, 41, 19, 0.1, f);
  ode_thread_init();
  dSpaceID space = dSimpleSpaceCreate(nullptr);
  dSpaceSetCleanup(space, 0);
  int compared = 0, same = 0, none = 0, edge_only = 0;
  double worst = 0.0;
  {
    OdeGround ground(space, field);
    const double r = 0.005;
    dGeomID g = dCreateSphere(nullptr, r);
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> ux(-0.7, 2.7), uy(-0.6, 0.8), ud(-0.004, 0.004);
    for (int n = 0; n < 4000; ++n) {
      // every fourth on a cell edge or diagonal
      double x = ux(rng), y = uy(rng);
      if (n % 4 == 1) x = -1.0 + 0.1 * std::round((x + 1.0) / 0.1);
      if (n % 4 == 2) y = -0.8 + 0.1 * std::round((y + 0.8) / 0.1);
      if (n % 4 == 3) y = -0.8 + (x + 1.0) - 0.1 * std::round((x + 1.0 - (y + 0.8)) / 0.1);
      const double c[3] = {x, y, field.height(x, y) + r - ud(rng)};
      dGeomSetPosition(g, c[0], c[1], c[2]);
      dContactGeom a{}, b{};
      const bool hit_ode = deepest_contact(g, ground.geom(), a);
      const bool hit_grid = grid_sphere_contact(field, c, r, b);
      if (!hit_ode && !hit_grid) {
        ++none;
        continue;
      }
      if (hit_ode != hit_grid) {
        // ODE tests triangle faces (and vertices), not edges: over a convex edge, where the foot
        // of the perpendicular misses both faces, it finds nothing; the grid takes the face
        // under the centre. Only ever on an edge (n % 4 != 0 puts the sphere on one), shallow.
        EXPECT_FALSE(hit_ode) << x << " " << y;
        EXPECT_NE(n % 4, 0) << x << " " << y << " depth " << b.depth;
        ++edge_only;
        continue;
      }
      ++compared;
      double diff = std::abs(a.depth - b.depth);
      for (int k = 0; k < 3; ++k)
        diff = std::max({diff, std::abs(a.normal[k] - b.normal[k]), std::abs(a.pos[k] - b.pos[k])});
      if (n % 4 == 0) {
        // inside a face: the same contact
        EXPECT_LT(diff, 1e-12) << x << " " << y;
        ++same;
      } else {
        // on an edge both faces touch: ODE may take the other one, as deep to 5e-5 m
        EXPECT_LT(std::abs(a.depth - b.depth), 5e-5) << x << " " << y;
        worst = std::max(worst, std::abs(a.depth - b.depth));
      }
    }
    dGeomDestroy(g);
  }
  dSpaceDestroy(space);
  EXPECT_GT(none, 100);
  EXPECT_GT(same, 400);  // face samples compared
  EXPECT_GT(compared, 1500);
  EXPECT_LT(edge_only, 0.15 * compared) << edge_only << " of " << compared << ", worst " << worst;
}

// The one-body pelvis is the welded pair of hip links as one body: the same mass, centre of mass
// and motion (to the solver's rounding) over a swinging start on a bumpy field.
TEST(Model3dFastPath, OneBodyPelvisMovesLikeTheWeldedPair) {
  FlameParams one = current_params();
  one.one_body_pelvis = true;
  ode_thread_init();
  const terrain::Heightfield field = make_field(-1.0, -1.0, 41, 21, 0.1, [](double x, double y) {
    return 0.01 * std::sin(3 * x) * std::cos(2 * y);
  });
  FlameWorld a(current_params(), field, swinging_pose()), b(one, field, swinging_pose());
  EXPECT_NEAR(a.total_mass_kg(), b.total_mass_kg(), 1e-12);
  std::array<Vec3, kNumBodies> xa, xb;
  std::array<Eigen::Vector4d, kNumBodies> qa, qb;
  a.body_poses(xa, qa);
  b.body_poses(xb, qb);
  for (int k = 0; k < kNumBodies; ++k) EXPECT_LT((xa[k] - xb[k]).norm(), 1e-12) << k;
  const std::array<double, kNumActuators> target{0.0, -0.2, 0.0, 0.1, 0.3, -0.5, 0.2};
  for (int i = 0; i < 300; ++i) {
    ASSERT_EQ(a.step(hold(a.readout(), target, 20, 0.5)), StepStatus::ok);
    ASSERT_EQ(b.step(hold(b.readout(), target, 20, 0.5)), StepStatus::ok);
  }
  const Readout &ra = a.readout(), &rb = b.readout();
  EXPECT_LT((ra.com - rb.com).norm(), 1e-6);
  EXPECT_NEAR(ra.torso_pitch, rb.torso_pitch, 1e-6);
  EXPECT_NEAR(ra.torso_roll, rb.torso_roll, 1e-6);
  EXPECT_NEAR(ra.hip_add, rb.hip_add, 1e-6);
  EXPECT_NEAR(ra.knee[1], rb.knee[1], 1e-6);
  a.body_poses(xa, qa);
  b.body_poses(xb, qb);
  for (int k = 0; k < kNumBodies; ++k) EXPECT_LT((xa[k] - xb[k]).norm(), 1e-6) << k;
}

// ---- determinism ----------------------------------------------------------------------------
std::vector<double> run_trial(int seed, int steps, const FlameParams& params = {}) {
  const terrain::Heightfield field = make_field(-1.0, -1.0, 41, 21, 0.1, [seed](double x, double y) {
    return 0.01 * std::sin(3 * x + seed) * std::cos(2 * y);
  });
  StartPose s = swinging_pose();
  s.hip_y_m = 0.01 * seed;
  FlameWorld w(params, field, s);
  std::vector<double> out;
  const std::array<double, kNumActuators> target{0.0, -0.2, 0.0, 0.1, 0.3, -0.5, 0.2};
  for (int i = 0; i < steps; ++i) {
    if (w.step(hold(w.readout(), target, 20, 0.5)) != StepStatus::ok) break;
    const Readout& r = w.readout();
    for (double v : {r.torso_pitch, r.torso_roll, r.torso_yaw, r.hip_add, r.hip[0], r.knee[1],
                     r.ankle_roll[0], r.ankle_roll[1], r.com.x(), r.com.y(), r.com.z(),
                     r.ground_force_N.z()})
      out.push_back(v);
  }
  return out;
}

// trials 0, 1 on the current path, 2, 3 on the fast path
TEST(Model3dDeterminism, TwoThreadsGiveBitwiseTheSameTrials) {
  constexpr int kTrials = 4, kSteps = 600;
  const auto params = [](int t) { return t < 2 ? current_params() : fast_params(); };
  ode_thread_init();
  std::vector<std::vector<double>> serial(kTrials), parallel(kTrials);
  for (int t = 0; t < kTrials; ++t) serial[t] = run_trial(t, kSteps, params(t));
  int threads = 0;
#pragma omp parallel num_threads(2)
  {
    ode_thread_init();
#pragma omp single
    threads = omp_get_num_threads();
#pragma omp for schedule(static, 1)
    for (int t = 0; t < kTrials; ++t) parallel[t] = run_trial(t, kSteps, params(t));
  }
  EXPECT_EQ(threads, 2);
  for (int t = 0; t < kTrials; ++t) {
    ASSERT_EQ(serial[t].size(), 12u * kSteps) << "trial " << t << " ended early";
    ASSERT_EQ(serial[t].size(), parallel[t].size()) << t;
    EXPECT_EQ(std::memcmp(serial[t].data(), parallel[t].data(), serial[t].size() * sizeof(double)), 0)
        << "trial " << t;
  }
}

// ---- parameters ------------------------------------------------------------------------------
TEST(Model3dParams, YamlEqualsDefaults) {
  const FlameParams file = load_flame_params(kSource + "/configs/models/flame.yaml");
  EXPECT_EQ(write_config(file), write_config(FlameParams{}));
}

TEST(Model3dParams, BadKeysAndValuesAreLocatedErrors) {
  const auto error_of = [](const std::string& text) -> std::string {
    try {
      read_flame_params(parse_yaml_text(text, "flame_bad.yaml"));
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  };
  std::string e = error_of("gravity: 9.81\ntorso: {mas: 5}\n");
  EXPECT_NE(e.find("torso.mas"), std::string::npos) << e;
  EXPECT_NE(e.find("flame_bad.yaml:2"), std::string::npos) << e;
  e = error_of("dt: -0.001\n");
  EXPECT_NE(e.find("dt"), std::string::npos) << e;
  e = error_of("knee_limit: {min: 0.5, max: 0}\n");
  EXPECT_NE(e.find("knee_limit"), std::string::npos) << e;
  EXPECT_NE(e.find("flame_bad.yaml:1"), std::string::npos) << e;
  EXPECT_EQ(error_of("contact: {k: 60000}\n"), "");
}

}  // namespace
