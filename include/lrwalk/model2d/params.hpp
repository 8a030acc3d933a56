// Parameters of the planar seven-link human model (paper Section 2.1, Tables 1 and 2, Section 2.3).
// Defaults are the paper's values; configs/models/human2d.yaml lists them and any can be overridden.
#pragma once

#include <array>
#include <numbers>

#include "lrwalk/core/config.hpp"

namespace lrwalk::model2d {

/// The upper body (torso, arms, head): its length plays no role in the dynamics (Table 1 note).
struct TorsoParams {
  double mass_kg = 47.5;
  double com_m = 0.316;  ///< hip to centre of mass, along the torso axis
  double inertia_kgm2 = 2.966;  ///< about the centre of mass
  template <class V>
  void visit(V& v) {
    v("mass", mass_kg, above(0, "kg"));
    v("com", com_m, at_least(0, "m"));
    v("inertia", inertia_kgm2, above(0, "kg m^2"));
  }
};

/// A thigh or a shank: centre of mass measured from the parent (proximal) joint.
struct SegmentParams {
  double mass_kg;
  double length_m;
  double com_m;
  double inertia_kgm2;  ///< about the centre of mass
  template <class V>
  void visit(V& v) {
    v("mass", mass_kg, above(0, "kg"));
    v("length", length_m, above(0, "m"));
    v("com", com_m, at_least(0, "m"));
    v("inertia", inertia_kgm2, above(0, "kg m^2"));
  }
};

/// The foot, the triangle heel-toe-ankle: with the sole level the heel is at
/// (-heel_to_instep, -ankle_height) and the toe at (length - heel_to_instep, -ankle_height)
/// from the ankle. Its centre of mass is the triangle's centroid (Section 2.1: "the geometric
/// centre of the foot"), 0.057 m from the ankle with the defaults (Table 1).
struct FootParams {
  double mass_kg = 1.02;
  double length_m = 0.210;          ///< heel to toe
  double heel_to_instep_m = 0.052;  ///< heel to the point under the ankle
  double ankle_height_m = 0.068;    ///< instep to ankle
  double inertia_kgm2 = 0.005;      ///< about the centre of mass
  template <class V>
  void visit(V& v) {
    v("mass", mass_kg, above(0, "kg"));
    v("length", length_m, above(0, "m"));
    v("heel_to_instep", heel_to_instep_m, at_least(0, "m"));
    v("ankle_height", ankle_height_m, above(0, "m"));
    v("inertia", inertia_kgm2, above(0, "kg m^2"));
  }
};

/// When a soft joint limit's damper acts (docs/MODEL2D.md, "Parameters").
enum class LimitDamping {
  always,    ///< a PD law beyond the limit: the damper resists motion into and out of it
  approach,  ///< the damper acts only while the joint moves further into the limit; on the way
             ///< back the limit is a pure spring and returns what it stored
};
constexpr auto enum_names(LimitDamping) {
  return std::array{std::pair{LimitDamping::always, "always"},
                    std::pair{LimitDamping::approach, "approach"}};
}

/// A soft joint limit (Table 2): a PD torque acting only beyond [min, max], only pushing back.
struct JointLimitParams {
  double min_rad;
  double max_rad;
  double kp_Nm_per_rad;
  double kd_Nms_per_rad;
  LimitDamping damping = LimitDamping::always;
  template <class V>
  void visit(V& v) {
    v("min", min_rad, between(-std::numbers::pi, std::numbers::pi, "rad"));
    v("max", max_rad, between(-std::numbers::pi, std::numbers::pi, "rad"));
    v("kp", kp_Nm_per_rad, at_least(0, "N m/rad"));
    v("kd", kd_Nms_per_rad, at_least(0, "N m s/rad"));
    v("damping", damping);
  }
};

/// Whether the normal damper of a penetrating contact point may pull (docs/MODEL2D.md, "Ground
/// contact"; docs/REPRODUCTION.md, E30).
enum class ContactDamper {
  push_only,  ///< Fn = max(0, k delta - c v_n): the contact only pushes, so a point that leaves
              ///< the ground faster than k delta / c feels no force before it is out
  push_pull,  ///< Fn = k delta - c v_n while delta > 0: the damper also resists a point leaving the
              ///< ground (the linear spring-damper of many penalty codes); friction is capped by
              ///< mu max(0, Fn)
};
constexpr auto enum_names(ContactDamper) {
  return std::array{std::pair{ContactDamper::push_only, "push_only"},
                    std::pair{ContactDamper::push_pull, "push_pull"}};
}

/// Penalty contact at heel and toe (Section 2.3, after Haavisto & Hyotyniemi 2004).
struct ContactParams {
  double k_N_per_m = 50000;       ///< normal spring
  double c_Ns_per_m = 2500;       ///< normal damper
  double kt_N_per_m = 50000;      ///< tangential spring, anchored where the point touched down
  double ct_Ns_per_m = 2500;      ///< tangential damper
  double mu_static = 1.2;
  double mu_kinetic = 0.6;
  ContactDamper damper = ContactDamper::push_only;
  template <class V>
  void visit(V& v) {
    v("k", k_N_per_m, above(0, "N/m"));
    v("c", c_Ns_per_m, at_least(0, "N s/m"));
    v("kt", kt_N_per_m, above(0, "N/m"));
    v("ct", ct_Ns_per_m, at_least(0, "N s/m"));
    v("mu_static", mu_static, at_least(0));
    v("mu_kinetic", mu_kinetic, at_least(0));
    v("damper", damper);
  }
};

/// Everything physical about the 2D walker.
struct Human2dParams {
  TorsoParams torso;
  SegmentParams thigh{7.00, 0.430, 0.186, 0.134};
  SegmentParams shank{3.26, 0.430, 0.186, 0.055};
  FootParams foot;
  double gravity_mps2 = 9.81;
  // Table 2's angles; its P and D gains times 10 (docs/REPRODUCTION.md: with Table 2's numbers
  // in N m/rad the knee sinks 8-22 deg into its limit under walking loads, where the paper
  // reports "typically < 1 deg overshoot"; configs/models/human2d_table2_limits.yaml has them)
  JointLimitParams hip_limit{-std::numbers::pi / 3, std::numbers::pi / 3, 1000, 50};
  JointLimitParams knee_limit{-std::numbers::pi / 2, 0, 3000, 150};
  JointLimitParams ankle_limit{-std::numbers::pi / 4, std::numbers::pi / 4, 50, 2.5};
  ContactParams contact;
  template <class V>
  void visit(V& v) {
    v("torso", torso);
    v("thigh", thigh);
    v("shank", shank);
    v("foot", foot);
    v("gravity", gravity_mps2, at_least(0, "m/s^2"));
    v("hip_limit", hip_limit);
    v("knee_limit", knee_limit);
    v("ankle_limit", ankle_limit);
    v("contact", contact);
  }
};

/// Mass (kg) and inertia about the centre of mass (kg m^2) of the seven bodies, in the body order
/// torso, thigh_l, shank_l, foot_l, thigh_r, shank_r, foot_r.
struct BodyInertia {
  std::array<double, 7> mass_kg;
  std::array<double, 7> inertia_kgm2;
};
inline BodyInertia body_inertia(const Human2dParams& p) {
  return {{p.torso.mass_kg, p.thigh.mass_kg, p.shank.mass_kg, p.foot.mass_kg, p.thigh.mass_kg,
           p.shank.mass_kg, p.foot.mass_kg},
          {p.torso.inertia_kgm2, p.thigh.inertia_kgm2, p.shank.inertia_kgm2, p.foot.inertia_kgm2,
           p.thigh.inertia_kgm2, p.shank.inertia_kgm2, p.foot.inertia_kgm2}};
}

/// The key ("hip_limit", "knee_limit", "ankle_limit") of the first joint limit with min > max,
/// or nullptr when all are consistent.
inline const char* inverted_joint_limit(const Human2dParams& p) {
  if (p.hip_limit.min_rad > p.hip_limit.max_rad) return "hip_limit";
  if (p.knee_limit.min_rad > p.knee_limit.max_rad) return "knee_limit";
  if (p.ankle_limit.min_rad > p.ankle_limit.max_rad) return "ankle_limit";
  return nullptr;
}

}  // namespace lrwalk::model2d
