// Parameters of the nine-link 3D walker modelled on TU Delft's Flame (paper Section 2.1; what is
// known of the robot: docs/MODEL3D.md). Defaults equal configs/models/flame.yaml (a test checks
// it); every value's source or assumption is stated there and in docs/MODEL3D.md.
//
// Segment frames in the zero pose (all joint angles zero: torso upright, legs vertical, feet
// level): x forward, y left, z up. Inertias are those of uniform boxes of the given dimensions
// about the centre of mass (dMassSetBoxTotal).
#pragma once

#include <numbers>
#include <string>

#include "lrwalk/core/config.hpp"

namespace lrwalk::model3d {

/// A link modelled as a uniform box: `length` along the link's axis, `depth` along x, `width`
/// along y (for the torso, thighs and shanks the axis is z; for a hip link it is y).
struct BoxLinkParams {
  double mass_kg;
  double length_m;
  double depth_m;
  double width_m;
  /// centre of mass from the parent (proximal) joint along the link's axis, m; for the torso
  /// measured up from the pelvis centre
  double com_m;
  template <class V>
  void visit(V& v) {
    v("mass", mass_kg, above(0, "kg"));
    v("length", length_m, above(0, "m"));
    v("depth", depth_m, above(0, "m"));
    v("width", width_m, above(0, "m"));
    v("com", com_m, at_least(0, "m"));
  }
};

/// The hip link: a box spanning from the pelvis centre to its hip joint (half the pelvis width);
/// its centre of mass is the middle of that span.
struct HipLinkParams {
  double mass_kg = 0.219;
  double length_m = 0.083;  ///< lateral size of the box (inertia only; the span is pelvis_width/2)
  double depth_m = 0.05;
  double height_m = 0.05;
  template <class V>
  void visit(V& v) {
    v("mass", mass_kg, above(0, "kg"));
    v("length", length_m, above(0, "m"));
    v("depth", depth_m, above(0, "m"));
    v("height", height_m, above(0, "m"));
  }
};

/// The foot: a box length x width x thickness (sole at its bottom face); the ankle sits
/// `ankle_height` above the sole and `heel_to_ankle` in front of the heel. Centre of mass at the
/// box centre.
struct FootBoxParams {
  double mass_kg = 0.164;
  double length_m = 0.2;        ///< heel to toe, along x
  double width_m = 0.1;         ///< along y
  double thickness_m = 0.014;   ///< along z
  double heel_to_ankle_m = 0.05;
  double ankle_height_m = 0.043;
  template <class V>
  void visit(V& v) {
    v("mass", mass_kg, above(0, "kg"));
    v("length", length_m, above(0, "m"));
    v("width", width_m, above(0, "m"));
    v("thickness", thickness_m, above(0, "m"));
    v("heel_to_ankle", heel_to_ankle_m, at_least(0, "m"));
    v("ankle_height", ankle_height_m, above(0, "m"));
  }
};

/// A soft joint limit: an ODE hinge stop whose ERP/CFM make it a spring k and damper c acting only
/// beyond [min, max] (and only pushing back). Angles in this model's sign convention.
struct SoftLimitParams {
  double min_rad;
  double max_rad;
  double k_Nm_per_rad = 5000;
  double c_Nms_per_rad = 50;
  template <class V>
  void visit(V& v) {
    v("min", min_rad, between(-3.1, 3.1, "rad"));
    v("max", max_rad, between(-3.1, 3.1, "rad"));
    v("k", k_Nm_per_rad, above(0, "N m/rad"));
    v("c", c_Nms_per_rad, at_least(0, "N m s/rad"));
  }
};

/// The passive ankle roll: a torsional spring-damper about the foot's x axis, rest angle 0
/// (implemented as a two-sided ODE stop, stable at any stiffness).
struct AnkleRollParams {
  double k_Nm_per_rad = 30;
  double c_Nms_per_rad = 0.5;
  template <class V>
  void visit(V& v) {
    v("k", k_Nm_per_rad, above(0, "N m/rad"));
    v("c", c_Nms_per_rad, at_least(0, "N m s/rad"));
  }
};

/// Foot-ground contact (Section 2.3): the 2D model's heel and toe points each become two small
/// spheres at the sole corners, each carrying half the point's spring and damper, one contact
/// (the deepest) per sphere, so a flat foot has the 2D foot's total stiffness 2 k.
struct ContactParams3d {
  double k_N_per_m = 50000;      ///< normal spring per 2D contact point (heel or toe)
  double c_Ns_per_m = 2500;      ///< normal damper per 2D contact point
  double mu = 1.2;               ///< Coulomb friction (dContactApprox1), the 2D static value
  double sphere_radius_m = 0.005;
  template <class V>
  void visit(V& v) {
    v("k", k_N_per_m, above(0, "N/m"));
    v("c", c_Ns_per_m, at_least(0, "N s/m"));
    v("mu", mu, at_least(0));
    v("sphere_radius", sphere_radius_m, above(0, "m"));
  }
};

/// Everything physical and numerical about the 3D walker.
struct FlameParams {
  double gravity_mps2 = 9.81;
  double dt_s = 0.001;  ///< Section 2.1: 0.001 s, Flame's control period
  BoxLinkParams torso{5.81, 0.3, 0.1, 0.2, 0.15};
  HipLinkParams hip_link;
  double pelvis_width_m = 0.166;  ///< hip joint to hip joint
  BoxLinkParams thigh{1.94, 0.3155, 0.05, 0.05, 0.15775};
  BoxLinkParams shank{0.26, 0.2915, 0.04, 0.04, 0.14575};
  FootBoxParams foot;
  SoftLimitParams hip_add_limit{-0.35, 0.35};
  SoftLimitParams hip_limit{-std::numbers::pi / 3, std::numbers::pi / 3};
  SoftLimitParams knee_limit{-std::numbers::pi / 2, 0};
  SoftLimitParams ankle_limit{-std::numbers::pi / 4, std::numbers::pi / 4};
  AnkleRollParams ankle_roll;
  ContactParams3d contact;
  double world_erp = 0.2;     ///< ERP of the ordinary joint rows (ODE default)
  double world_cfm = 1e-10;   ///< CFM of the ordinary joint rows (ODE default, double precision)
  double max_speed_mps = 50;          ///< any body faster than this: diverged
  double max_angular_speed_radps = 500;
  /// The fast path (docs/MODEL3D.md "Speed"), the default since session 8; each part on its own,
  /// false gives the original path for comparison: the sole spheres' contacts from the
  /// closed-form sphere-vs-grid collider (grid_sphere_contact) instead of ODE's heightfield
  /// collider, which finds no contact over a convex edge of the grid (and no ODE heightfield is
  /// built) ...
  bool grid_contact = true;
  /// ... and the two hip links as one rigid pelvis body (the same mass and inertia) instead of
  /// two bodies welded by a fixed joint (one body and six constraint rows fewer in dWorldStep).
  bool one_body_pelvis = true;

  template <class V>
  void visit(V& v) {
    v("gravity", gravity_mps2, at_least(0, "m/s^2"));
    v("dt", dt_s, between(1e-5, 0.01, "s"));
    v("torso", torso);
    v("hip_link", hip_link);
    v("pelvis_width", pelvis_width_m, above(0, "m"));
    v("thigh", thigh);
    v("shank", shank);
    v("foot", foot);
    v("hip_add_limit", hip_add_limit);
    v("hip_limit", hip_limit);
    v("knee_limit", knee_limit);
    v("ankle_limit", ankle_limit);
    v("ankle_roll", ankle_roll);
    v("contact", contact);
    v("world_erp", world_erp, between(0, 1));
    v("world_cfm", world_cfm, between(0, 1));
    v("max_speed", max_speed_mps, above(0, "m/s"));
    v("max_angular_speed", max_angular_speed_radps, above(0, "rad/s"));
    v("grid_contact", grid_contact);
    v("one_body_pelvis", one_body_pelvis);
  }

  /// Hip height standing straight on flat ground (sole to hip joint), m: thigh + shank + ankle
  /// height (0.65 m with the defaults). Terrain roughness in 3D is quoted in % of it.
  double leg_length_m() const { return thigh.length_m + shank.length_m + foot.ankle_height_m; }
  /// Sum of the nine segment masses, kg.
  double total_mass_kg() const {
    return torso.mass_kg + 2 * (hip_link.mass_kg + thigh.mass_kg + shank.mass_kg + foot.mass_kg);
  }
};

/// Reads a parameter file (e.g. configs/models/flame.yaml) over the defaults. Unknown keys,
/// out-of-range values and limits with min > max are InputErrors naming file, line and key.
FlameParams load_flame_params(const std::string& path);
/// The same from an already loaded document (config overrides applied by the caller).
FlameParams read_flame_params(const YamlDoc& doc);

/// ERP and CFM that make an ODE constraint row act as a spring k and damper c over a step h
/// (ODE manual: ERP = h k / (h k + c), CFM = 1 / (h k + c)).
struct SoftRow {
  double erp;
  double cfm;
};
inline SoftRow soft_row(double k, double c, double h) { return {h * k / (h * k + c), 1.0 / (h * k + c)}; }

}  // namespace lrwalk::model3d
