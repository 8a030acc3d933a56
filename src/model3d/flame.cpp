// The nine-link Flame walker in ODE (docs/MODEL3D.md): bodies and joints built in the zero pose
// (where every ODE joint angle is zero), then moved into the start pose; one dWorldStep per step.
#include "lrwalk/model3d/flame.hpp"

#include <algorithm>
#include <cmath>
#include <mutex>

#include <Eigen/Geometry>
#include <ode/ode.h>

#include "lrwalk/model3d/ground.hpp"

namespace lrwalk::model3d {

namespace {

using Mat3 = Eigen::Matrix3d;

constexpr int kSpheres = 8;  // per foot: heel +y, heel -y, toe +y, toe -y
constexpr int kSidesL = 0, kSidesR = 1;

// ODE's universal joint measures angle 1 (pitch, axis +y on the shank) as shank relative to foot
// about +y and angle 2 (roll, axis +x on the foot) as shank relative to foot about +x: our ankle
// angle (foot - shank about -y) is +angle1, our roll (foot relative to shank about +x) is -angle2
// (checked by the sign tests).
constexpr double kAnklePitchSign = 1.0;
constexpr double kAnkleRollSign = -1.0;

// rotation by a about -y: the sagittal "positive" rotation of the 2D conventions
Mat3 pitch_rot(double a) { return Eigen::AngleAxisd(a, -Vec3::UnitY()).toRotationMatrix(); }
Mat3 roll_rot(double a) { return Eigen::AngleAxisd(a, Vec3::UnitX()).toRotationMatrix(); }

Vec3 vec(const dReal* v) { return {v[0], v[1], v[2]}; }
Mat3 mat(const dReal* R) {
  Mat3 m;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m(i, j) = R[4 * i + j];
  return m;
}
void to_ode(const Mat3& m, dMatrix3 R) {
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) R[4 * i + j] = m(i, j);
    R[4 * i + 3] = 0;
  }
}

// pitch (about -y), roll, yaw of R = Rz(yaw) Ry(-pitch) Rx(roll), and their time derivatives
// from the world angular velocity w
struct Euler {
  double pitch, roll, yaw, pitch_rate, roll_rate, yaw_rate;
};
Euler euler_of(const Mat3& R, const Vec3& w) {
  Euler e{};
  e.pitch = std::asin(std::clamp(R(2, 0), -1.0, 1.0));
  e.roll = std::atan2(R(2, 1), R(2, 2));
  e.yaw = std::atan2(R(1, 0), R(0, 0));
  const double cy = std::cos(e.yaw), sy = std::sin(e.yaw);
  // w = yaw' z + theta' Rz y + roll' Rz Ry x with theta = -pitch
  const double s = w.x() * cy + w.y() * sy;
  const double cp = std::max(std::cos(e.pitch), 1e-9);
  e.roll_rate = s / cp;
  e.pitch_rate = -(-w.x() * sy + w.y() * cy);
  e.yaw_rate = w.z() - s * std::tan(e.pitch);
  return e;
}

bool finite(const Vec3& v) { return std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z()); }

std::once_flag g_ode_init;

}  // namespace

void ode_thread_init() {
  std::call_once(g_ode_init, [] { dInitODE2(0); });
  dAllocateODEDataForThread(dAllocateMaskAll);
}

struct FlameWorld::Impl {
  FlameParams p;
  terrain::Heightfield field;
  dWorldID world = nullptr;
  dSpaceID space = nullptr;
  dJointGroupID contacts = nullptr;
  dThreadingImplementationID threading = nullptr;
  std::unique_ptr<OdeGround> ground;
  std::array<dBodyID, kNumBodies> body{};
  dJointID hip_add = nullptr, pelvis_fixed = nullptr;
  std::array<dJointID, 2> hip{}, knee{}, ankle{};  // [0] left, [1] right
  std::array<dGeomID, kSpheres> sphere{};  // foot f (0 left, 1 right): sphere 4 f + corner
  std::array<dJointFeedback, kSpheres> feedback{};
  int n_contacts = 0;
  std::array<Vec3, kNumBodies> ext_torque{};
  std::array<double, kNumBodies> mass_kg{};  // of each body, read once after build()
  double total_mass_kg = 0.0;
  Readout r;
  bool diverged = false;
  double swing_clearance_m = 0.0;

  ~Impl() {
    // contacts, the geoms (the heightfield geom before its data), the space, the world with its
    // bodies and joints, then the threading implementation it used
    if (contacts) dJointGroupDestroy(contacts);
    for (dGeomID g : sphere)
      if (g) dGeomDestroy(g);
    ground.reset();
    if (space) dSpaceDestroy(space);
    if (world) dWorldDestroy(world);
    if (threading) dThreadingFreeImplementation(threading);
  }

  // foot-frame (origin at the ankle, zero pose axes) centre of sphere k of a foot
  Vec3 sphere_offset(int k) const {
    const auto& f = p.foot;
    const double rad = p.contact.sphere_radius_m;
    const double x = (k < 2) ? -f.heel_to_ankle_m + rad : f.length_m - f.heel_to_ankle_m - rad;
    const double y = (k % 2 == 0) ? 0.5 * f.width_m - rad : -(0.5 * f.width_m - rad);
    return {x, y, -f.ankle_height_m + rad};
  }
  Vec3 foot_com_offset() const {
    const auto& f = p.foot;
    return {0.5 * f.length_m - f.heel_to_ankle_m, 0.0, -f.ankle_height_m + 0.5 * f.thickness_m};
  }

  void build(const StartPose& pose);
  void place(const StartPose& pose);
  bool state_ok() const;
  void collide();
  void update_readout();
};

FlameWorld::FlameWorld(const FlameParams& params, const terrain::Heightfield& ground,
                       const StartPose& pose)
    : impl_(std::make_unique<Impl>()) {
  ode_thread_init();
  Impl& m = *impl_;
  m.p = params;
  m.field = ground;
  m.world = dWorldCreate();
  m.threading = dThreadingAllocateSelfThreadedImplementation();
  dWorldSetStepThreadingImplementation(m.world, dThreadingImplementationGetFunctions(m.threading),
                                       m.threading);
  configure_world(m.world, m.p);
  m.space = dSimpleSpaceCreate(nullptr);
  dSpaceSetCleanup(m.space, 0);
  m.contacts = dJointGroupCreate(0);
  if (!m.p.grid_contact) m.ground = std::make_unique<OdeGround>(m.space, ground);
  m.build(pose);
  for (int b = 0; b < kNumBodies; ++b) {
    dMass ms;
    dBodyGetMass(m.body[b], &ms);
    // one pelvis body stands for both hip links: each gets half its mass (at its centre)
    const bool pelvis = m.p.one_body_pelvis && (b == kHipLinkL || b == kHipLinkR);
    m.mass_kg[static_cast<std::size_t>(b)] = pelvis ? 0.5 * ms.mass : ms.mass;
    m.total_mass_kg += m.mass_kg[static_cast<std::size_t>(b)];
  }
  m.place(pose);
  m.diverged = !m.state_ok();
  // touching flags of the start state (contacts are created again in the first step)
  m.collide();
  dJointGroupEmpty(m.contacts);
  m.n_contacts = 0;
  m.update_readout();
}

FlameWorld::~FlameWorld() = default;

// Bodies and joints in the zero pose: pelvis centre at the origin, torso upright, legs vertical,
// feet level. ODE measures every joint angle from the relative orientation at joint set-up, so
// all angles are zero here.
void FlameWorld::Impl::build(const StartPose&) {
  const double pw = p.pelvis_width_m;
  const auto make = [&](Body b, double mass, double lx, double ly, double lz, const Vec3& at) {
    dBodyID id = dBodyCreate(world);
    dMass ms;
    dMassSetBoxTotal(&ms, mass, lx, ly, lz);
    dBodySetMass(id, &ms);
    dBodySetPosition(id, at.x(), at.y(), at.z());
    body[b] = id;
  };
  make(kTorso, p.torso.mass_kg, p.torso.depth_m, p.torso.width_m, p.torso.length_m,
       {0, 0, p.torso.com_m});
  if (p.one_body_pelvis) {
    // the two hip link boxes as one body at the pelvis centre: their masses added about it
    dBodyID id = dBodyCreate(world);
    dMass total, half;
    dMassSetZero(&total);
    for (const double y : {0.25 * pw, -0.25 * pw}) {
      dMassSetBoxTotal(&half, p.hip_link.mass_kg, p.hip_link.depth_m, p.hip_link.length_m,
                       p.hip_link.height_m);
      dMassTranslate(&half, 0, y, 0);
      dMassAdd(&total, &half);
    }
    dBodySetMass(id, &total);
    dBodySetPosition(id, 0, 0, 0);
    body[kHipLinkL] = body[kHipLinkR] = id;
  } else {
    make(kHipLinkL, p.hip_link.mass_kg, p.hip_link.depth_m, p.hip_link.length_m,
         p.hip_link.height_m, {0, 0.25 * pw, 0});
    make(kHipLinkR, p.hip_link.mass_kg, p.hip_link.depth_m, p.hip_link.length_m,
         p.hip_link.height_m, {0, -0.25 * pw, 0});
  }
  for (int s = 0; s < 2; ++s) {
    const double y = (s == kSidesL ? 0.5 : -0.5) * pw;
    const Body thigh = s == kSidesL ? kThighL : kThighR;
    const Body shank = s == kSidesL ? kShankL : kShankR;
    const Body foot = s == kSidesL ? kFootL : kFootR;
    const Vec3 hip_at(0, y, 0);
    const Vec3 knee_at = hip_at - Vec3(0, 0, p.thigh.length_m);
    const Vec3 ankle_at = knee_at - Vec3(0, 0, p.shank.length_m);
    make(thigh, p.thigh.mass_kg, p.thigh.depth_m, p.thigh.width_m, p.thigh.length_m,
         hip_at - Vec3(0, 0, p.thigh.com_m));
    make(shank, p.shank.mass_kg, p.shank.depth_m, p.shank.width_m, p.shank.length_m,
         knee_at - Vec3(0, 0, p.shank.com_m));
    make(foot, p.foot.mass_kg, p.foot.length_m, p.foot.width_m, p.foot.thickness_m,
         ankle_at + foot_com_offset());

    const SoftRow lim_h = soft_row(p.hip_limit.k_Nm_per_rad, p.hip_limit.c_Nms_per_rad, p.dt_s);
    const SoftRow lim_k = soft_row(p.knee_limit.k_Nm_per_rad, p.knee_limit.c_Nms_per_rad, p.dt_s);
    const SoftRow lim_a = soft_row(p.ankle_limit.k_Nm_per_rad, p.ankle_limit.c_Nms_per_rad, p.dt_s);
    const SoftRow roll = soft_row(p.ankle_roll.k_Nm_per_rad, p.ankle_roll.c_Nms_per_rad, p.dt_s);

    // hip flexion: thigh (body 1) relative to its hip link about -y
    dJointID h = dJointCreateHinge(world, nullptr);
    dJointAttach(h, body[thigh], body[s == kSidesL ? kHipLinkL : kHipLinkR]);
    dJointSetHingeAnchor(h, hip_at.x(), hip_at.y(), hip_at.z());
    dJointSetHingeAxis(h, 0, -1, 0);
    dJointSetHingeParam(h, dParamLoStop, p.hip_limit.min_rad);
    dJointSetHingeParam(h, dParamHiStop, p.hip_limit.max_rad);
    dJointSetHingeParam(h, dParamStopERP, lim_h.erp);
    dJointSetHingeParam(h, dParamStopCFM, lim_h.cfm);
    hip[s] = h;

    // knee: shank relative to thigh about -y
    dJointID k = dJointCreateHinge(world, nullptr);
    dJointAttach(k, body[shank], body[thigh]);
    dJointSetHingeAnchor(k, knee_at.x(), knee_at.y(), knee_at.z());
    dJointSetHingeAxis(k, 0, -1, 0);
    dJointSetHingeParam(k, dParamLoStop, p.knee_limit.min_rad);
    dJointSetHingeParam(k, dParamHiStop, p.knee_limit.max_rad);
    dJointSetHingeParam(k, dParamStopERP, lim_k.erp);
    dJointSetHingeParam(k, dParamStopCFM, lim_k.cfm);
    knee[s] = k;

    // ankle: universal joint, axis 1 pitch (+y, fixed in the shank), axis 2 roll (+x, fixed in
    // the foot); pitch has soft limits, roll is the spring-damper (two-sided stop at 0)
    dJointID a = dJointCreateUniversal(world, nullptr);
    dJointAttach(a, body[shank], body[foot]);
    dJointSetUniversalAnchor(a, ankle_at.x(), ankle_at.y(), ankle_at.z());
    // (axis 2 first to z: the default axes are x and y, and ODE complains whenever the two are
    // momentarily parallel)
    dJointSetUniversalAxis2(a, 0, 0, 1);
    dJointSetUniversalAxis1(a, 0, 1, 0);
    dJointSetUniversalAxis2(a, 1, 0, 0);
    const double lo = kAnklePitchSign > 0 ? p.ankle_limit.min_rad : -p.ankle_limit.max_rad;
    const double hi = kAnklePitchSign > 0 ? p.ankle_limit.max_rad : -p.ankle_limit.min_rad;
    dJointSetUniversalParam(a, dParamLoStop, lo);
    dJointSetUniversalParam(a, dParamHiStop, hi);
    dJointSetUniversalParam(a, dParamStopERP, lim_a.erp);
    dJointSetUniversalParam(a, dParamStopCFM, lim_a.cfm);
    dJointSetUniversalParam(a, dParamLoStop2, 0.0);
    dJointSetUniversalParam(a, dParamHiStop2, 0.0);
    dJointSetUniversalParam(a, dParamStopERP2, roll.erp);
    dJointSetUniversalParam(a, dParamStopCFM2, roll.cfm);
    ankle[s] = a;

    // contact spheres at the sole corners, fixed to the foot
    for (int c = 0; c < 4; ++c) {
      dGeomID g = dCreateSphere(nullptr, p.contact.sphere_radius_m);
      dGeomSetBody(g, body[foot]);
      const Vec3 off = sphere_offset(c) - foot_com_offset();
      dGeomSetOffsetPosition(g, off.x(), off.y(), off.z());
      sphere[static_cast<std::size_t>(4 * s + c)] = g;
    }
  }

  // hip adduction: the left hip link relative to the torso about +x through the pelvis centre;
  // the right hip link is welded to the left one (one pelvis, one adduction angle)
  hip_add = dJointCreateHinge(world, nullptr);
  dJointAttach(hip_add, body[kHipLinkL], body[kTorso]);
  dJointSetHingeAnchor(hip_add, 0, 0, 0);
  dJointSetHingeAxis(hip_add, 1, 0, 0);
  const SoftRow lim_ad =
      soft_row(p.hip_add_limit.k_Nm_per_rad, p.hip_add_limit.c_Nms_per_rad, p.dt_s);
  dJointSetHingeParam(hip_add, dParamLoStop, p.hip_add_limit.min_rad);
  dJointSetHingeParam(hip_add, dParamHiStop, p.hip_add_limit.max_rad);
  dJointSetHingeParam(hip_add, dParamStopERP, lim_ad.erp);
  dJointSetHingeParam(hip_add, dParamStopCFM, lim_ad.cfm);
  if (!p.one_body_pelvis) {
    pelvis_fixed = dJointCreateFixed(world, nullptr);
    dJointAttach(pelvis_fixed, body[kHipLinkR], body[kHipLinkL]);
    dJointSetFixed(pelvis_fixed);
  }
}

// Moves the bodies from the zero pose into the start pose: the chain built from the pelvis with
// the pose angles (pelvis pitched by the torso pitch, torso rolled by -hip_add so both legs stay
// in vertical planes), shifted so the pelvis centre is above (hip_x, hip_y) and the lowest
// stance-sole sphere touches the terrain; velocities of a rigid rotation about the stance ankle.
void FlameWorld::Impl::place(const StartPose& pose) {
  const double pw = p.pelvis_width_m;
  const int st = pose.left_stance ? kSidesL : kSidesR;
  const int sw = 1 - st;
  std::array<Vec3, kNumBodies> pos;
  std::array<Mat3, kNumBodies> rot;
  std::array<Vec3, 2> hip_at, ankle_at;
  const Mat3 R_pelvis = pitch_rot(pose.torso_pitch_rad);
  rot[kTorso] = R_pelvis * roll_rot(-pose.hip_add_rad);
  pos[kTorso] = rot[kTorso] * Vec3(0, 0, p.torso.com_m);
  rot[kHipLinkL] = rot[kHipLinkR] = R_pelvis;
  // (one pelvis body: both entries are that body, at the pelvis centre)
  const double link_y = p.one_body_pelvis ? 0.0 : 0.25 * pw;
  pos[kHipLinkL] = R_pelvis * Vec3(0, link_y, 0);
  pos[kHipLinkR] = R_pelvis * Vec3(0, -link_y, 0);
  for (int s = 0; s < 2; ++s) {
    const bool stance = s == st;
    const double q_hip = stance ? pose.stance_hip_rad : pose.swing_hip_rad;
    const double q_knee = stance ? pose.stance_knee_rad : pose.swing_knee_rad;
    const double q_ankle = stance ? pose.stance_ankle_rad : pose.swing_ankle_rad;
    const Body thigh = s == kSidesL ? kThighL : kThighR;
    const Body shank = s == kSidesL ? kShankL : kShankR;
    const Body foot = s == kSidesL ? kFootL : kFootR;
    hip_at[s] = R_pelvis * Vec3(0, (s == kSidesL ? 0.5 : -0.5) * pw, 0);
    rot[thigh] = pitch_rot(pose.torso_pitch_rad + q_hip);
    rot[shank] = pitch_rot(pose.torso_pitch_rad + q_hip + q_knee);
    rot[foot] = pitch_rot(pose.torso_pitch_rad + q_hip + q_knee + q_ankle);
    pos[thigh] = hip_at[s] + rot[thigh] * Vec3(0, 0, -p.thigh.com_m);
    const Vec3 knee_at = hip_at[s] + rot[thigh] * Vec3(0, 0, -p.thigh.length_m);
    pos[shank] = knee_at + rot[shank] * Vec3(0, 0, -p.shank.com_m);
    ankle_at[s] = knee_at + rot[shank] * Vec3(0, 0, -p.shank.length_m);
    pos[foot] = ankle_at[s] + rot[foot] * foot_com_offset();
  }

  // the shift: pelvis above (hip_x, hip_y), lowest stance sphere on the terrain
  const double rad = p.contact.sphere_radius_m;
  const Body st_foot = st == kSidesL ? kFootL : kFootR;
  const Body sw_foot = sw == kSidesL ? kFootL : kFootR;
  const auto clearance = [&](int s, Body foot, double dz) {
    double c = 1e300;
    for (int k = 0; k < 4; ++k) {
      const Vec3 q = ankle_at[s] + rot[foot] * sphere_offset(k);
      const double x = q.x() + pose.hip_x_m, y = q.y() + pose.hip_y_m;
      c = std::min(c, q.z() + dz - rad - field.height(x, y));
    }
    return c;
  };
  const double dz = -clearance(st, st_foot, 0.0);
  swing_clearance_m = clearance(sw, sw_foot, dz);
  const Vec3 shift(pose.hip_x_m, pose.hip_y_m, dz);

  // velocities: everything but the stance foot rotates rigidly about the stance ankle (at rest);
  // the swing leg adds its hip rate about the swing hip
  const Vec3 w_all = pose.stance_rate_radps * -Vec3::UnitY();
  const Vec3 w_sw = pose.swing_hip_rate_radps * -(R_pelvis * Vec3::UnitY());
  for (int b = 0; b < kNumBodies; ++b) {
    dMatrix3 R;
    to_ode(rot[b], R);
    const Vec3 x = pos[b] + shift;
    dBodySetPosition(body[b], x.x(), x.y(), x.z());
    dBodySetRotation(body[b], R);
    Vec3 v = Vec3::Zero(), w = Vec3::Zero();
    if (b != st_foot) {
      w = w_all;
      v = w_all.cross(pos[b] - ankle_at[st]);
      const bool swing_leg = (sw == kSidesL) ? (b == kThighL || b == kShankL || b == kFootL)
                                             : (b == kThighR || b == kShankR || b == kFootR);
      if (swing_leg) {
        w += w_sw;
        v += w_sw.cross(pos[b] - hip_at[sw]);
      }
    }
    dBodySetLinearVel(body[b], v.x(), v.y(), v.z());
    dBodySetAngularVel(body[b], w.x(), w.y(), w.z());
  }
}

bool FlameWorld::Impl::state_ok() const {
  const double v2 = p.max_speed_mps * p.max_speed_mps;
  const double w2 = p.max_angular_speed_radps * p.max_angular_speed_radps;
  for (dBodyID b : body) {
    const Vec3 x = vec(dBodyGetPosition(b)), v = vec(dBodyGetLinearVel(b));
    const Vec3 w = vec(dBodyGetAngularVel(b));
    const dReal* q = dBodyGetQuaternion(b);
    if (!finite(x) || !finite(v) || !finite(w) || !std::isfinite(q[0]) || !std::isfinite(q[1]) ||
        !std::isfinite(q[2]) || !std::isfinite(q[3]))
      return false;
    if (v.squaredNorm() > v2 || w.squaredNorm() > w2 || x.cwiseAbs().maxCoeff() > 1e5) return false;
  }
  return true;
}

// One contact joint per touching sphere (its deepest contact), each carrying half a 2D point's
// spring and damper.
void FlameWorld::Impl::collide() {
  n_contacts = 0;
  r.touching.fill(false);
  const double k = 0.5 * p.contact.k_N_per_m, c = 0.5 * p.contact.c_Ns_per_m;
  for (int i = 0; i < kSpheres; ++i) {
    const dGeomID s = sphere[static_cast<std::size_t>(i)];
    dContactGeom g;
    const bool hit = p.grid_contact
                         ? grid_sphere_contact(field, dGeomGetPosition(s), p.contact.sphere_radius_m, g)
                         : deepest_contact(s, ground->geom(), g);
    if (!hit) continue;
    const dContact contact = soft_contact(g, k, c, p.contact.mu, p.dt_s);
    dJointID j = dJointCreateContact(world, contacts, &contact);
    dJointAttach(j, dGeomGetBody(s), nullptr);  // the foot and the static ground
    dJointSetFeedback(j, &feedback[static_cast<std::size_t>(n_contacts)]);
    ++n_contacts;
    // sphere i: foot i / 4, heel for corners 0, 1 and toe for 2, 3
    const int foot = i / 4, toe = (i % 4) / 2;
    r.touching[static_cast<std::size_t>(2 * foot + toe)] = true;
  }
}

void FlameWorld::Impl::update_readout() {
  // torso orientation to gravity
  const Euler et = euler_of(mat(dBodyGetRotation(body[kTorso])), vec(dBodyGetAngularVel(body[kTorso])));
  r.torso_pitch = et.pitch;
  r.torso_roll = et.roll;
  r.torso_yaw = et.yaw;
  r.torso_pitch_rate = et.pitch_rate;
  r.torso_roll_rate = et.roll_rate;
  r.torso_yaw_rate = et.yaw_rate;
  // joints (ODE getters, our signs)
  r.hip_add = dJointGetHingeAngle(hip_add);
  r.hip_add_rate = dJointGetHingeAngleRate(hip_add);
  double clearance = 1e300;
  const auto clear = [&](const Vec3& x) {
    clearance = std::min(clearance, x.z() - field.height(x.x(), x.y()));
  };
  for (int s = 0; s < 2; ++s) {
    r.hip[s] = dJointGetHingeAngle(hip[s]);
    r.hip_rate[s] = dJointGetHingeAngleRate(hip[s]);
    r.knee[s] = dJointGetHingeAngle(knee[s]);
    r.knee_rate[s] = dJointGetHingeAngleRate(knee[s]);
    r.ankle[s] = kAnklePitchSign * dJointGetUniversalAngle1(ankle[s]);
    r.ankle_rate[s] = kAnklePitchSign * dJointGetUniversalAngle1Rate(ankle[s]);
    r.ankle_roll[s] = kAnkleRollSign * dJointGetUniversalAngle2(ankle[s]);
    r.ankle_roll_rate[s] = kAnkleRollSign * dJointGetUniversalAngle2Rate(ankle[s]);
    const dBodyID thigh = body[s == kSidesL ? kThighL : kThighR];
    const Euler eh = euler_of(mat(dBodyGetRotation(thigh)), vec(dBodyGetAngularVel(thigh)));
    r.thigh_pitch[s] = eh.pitch;
    r.thigh_pitch_rate[s] = eh.pitch_rate;
    dVector3 a;
    dJointGetHingeAnchor(knee[s], a);
    r.knee_position[s] = vec(a);
    dJointGetUniversalAnchor(ankle[s], a);
    r.ankle_position[s] = vec(a);
    dJointGetHingeAnchor(hip[s], a);
    clear(vec(a));
    clear(r.knee_position[s]);
    clear(r.ankle_position[s]);
  }
  dVector3 x;
  dBodyGetRelPointPos(body[kTorso], 0, 0, -p.torso.com_m, x);
  r.hip_position = vec(x);
  clear(r.hip_position);
  dBodyGetRelPointPos(body[kTorso], 0, 0, p.torso.length_m - p.torso.com_m, x);
  clear(vec(x));
  r.body_clearance_m = clearance;
  // centre of mass
  Vec3 c = Vec3::Zero();
  for (int b = 0; b < kNumBodies; ++b)
    c += mass_kg[static_cast<std::size_t>(b)] * vec(dBodyGetPosition(body[b]));
  r.com = c / total_mass_kg;
}

StepStatus FlameWorld::step(const Torque7& tau) {
  Impl& m = *impl_;
  if (m.diverged) return StepStatus::diverged;
  for (double t : tau)
    if (!std::isfinite(t)) {
      m.diverged = true;
      return StepStatus::diverged;
    }
  // actuators: +tau on the child in its positive-angle direction (re-applied every step)
  dJointAddHingeTorque(m.hip_add, tau[kHipAdd]);
  dJointAddHingeTorque(m.hip[kSidesL], tau[kHipL]);
  dJointAddHingeTorque(m.hip[kSidesR], tau[kHipR]);
  dJointAddHingeTorque(m.knee[kSidesL], tau[kKneeL]);
  dJointAddHingeTorque(m.knee[kSidesR], tau[kKneeR]);
  // universal: body 1 (shank) gets +t1 axis1 (+y), body 2 (the foot) -t1 axis1: t1 about -y
  dJointAddUniversalTorques(m.ankle[kSidesL], kAnklePitchSign * tau[kAnkleL], 0);
  dJointAddUniversalTorques(m.ankle[kSidesR], kAnklePitchSign * tau[kAnkleR], 0);
  for (int b = 0; b < kNumBodies; ++b) {
    const Vec3& e = m.ext_torque[static_cast<std::size_t>(b)];
    if (e.squaredNorm() > 0) dBodyAddTorque(m.body[b], e.x(), e.y(), e.z());
    m.ext_torque[static_cast<std::size_t>(b)].setZero();
  }

  m.collide();
  dWorldStep(m.world, m.p.dt_s);
  // ground reaction: the contact joints' force on the feet (body 1 of every contact)
  Vec3 f = Vec3::Zero();
  for (int i = 0; i < m.n_contacts; ++i) f += vec(m.feedback[static_cast<std::size_t>(i)].f1);
  m.r.ground_force_N = f;
  dJointGroupEmpty(m.contacts);

  m.r.t_s += m.p.dt_s;
  if (!m.state_ok()) {
    m.diverged = true;
    return StepStatus::diverged;
  }
  m.update_readout();
  return StepStatus::ok;
}

const Readout& FlameWorld::readout() const { return impl_->r; }

void FlameWorld::body_poses(std::array<Vec3, kNumBodies>& position,
                            std::array<Eigen::Vector4d, kNumBodies>& quaternion) const {
  const Impl& m = *impl_;
  for (int b = 0; b < kNumBodies; ++b) {
    position[static_cast<std::size_t>(b)] = vec(dBodyGetPosition(m.body[b]));
    const dReal* q = dBodyGetQuaternion(m.body[b]);
    quaternion[static_cast<std::size_t>(b)] = {q[0], q[1], q[2], q[3]};
  }
  if (m.p.one_body_pelvis) {
    // the hip links' centres on the one pelvis body
    dVector3 x;
    for (const auto& [b, y] : {std::pair{kHipLinkL, 0.25}, std::pair{kHipLinkR, -0.25}}) {
      dBodyGetRelPointPos(m.body[b], 0, y * m.p.pelvis_width_m, 0, x);
      position[static_cast<std::size_t>(b)] = vec(x);
    }
  }
}

double FlameWorld::total_mass_kg() const { return impl_->total_mass_kg; }

const FlameParams& FlameWorld::params() const { return impl_->p; }

double FlameWorld::start_swing_clearance_m() const { return impl_->swing_clearance_m; }

void FlameWorld::add_external_torque(Body b, const Vec3& torque_Nm) {
  impl_->ext_torque[static_cast<std::size_t>(b)] += torque_Nm;
}

}  // namespace lrwalk::model3d
