# The nine-link 3D walker modelled on TU Delft's Flame (paper Section 2.1; docs/MODEL3D.md).
# These are also lrwalk's built-in defaults (model3d::FlameParams; a test checks they agree).
# The paper's Flame values (Wisse 2008; Locascio et al. 2012) are not public. Segment masses and
# lengths are those of a public C++/ODE re-implementation of this paper (FLAME.md), about 11 kg in
# total, kept unscaled (ASSUMPTION). Flame itself is published as ~15 kg: scaling every mass by
# 15/10.97 = 1.37 (and the inertias with it) would leave every angle-only behaviour of passive
# dynamics unchanged but need 1.37x the torques (and 1.37x the contact stiffness for the same
# sinkage); we keep the re-implementation's values, whose contact and limit gains were tuned with them.
# Box dimensions other than a segment's length are ASSUMPTIONS (plausible robot link sections);
# inertias follow from uniform boxes (dMassSetBoxTotal) about each centre of mass.
# Units: kg, m, rad, N m/rad, N m s/rad, N/m, N s/m, s.
gravity: 9.81          # standard gravity, as the 2D model
dt: 0.001              # Section 2.1: 0.001 s, Flame's real-time control period
# torso: 5.81 kg, 0.3 m (re-implementation); section 0.1 x 0.2 m and COM at mid-length (assumed)
torso: {mass: 5.81, length: 0.3, depth: 0.1, width: 0.2, com: 0.15}
# hip link: 0.219 kg, 0.083 m (re-implementation), lateral box; section 0.05 x 0.05 m (assumed)
hip_link: {mass: 0.219, length: 0.083, depth: 0.05, height: 0.05}
pelvis_width: 0.166    # hip joint spacing = 2 x the hip link's 0.083 m (assumed: each hip link spans half the pelvis)
# thigh: 1.94 kg, 0.3155 m (re-implementation); section 0.05 x 0.05 m, COM at mid-length (assumed)
thigh: {mass: 1.94, length: 0.3155, depth: 0.05, width: 0.05, com: 0.15775}
# shank: 0.26 kg, 0.2915 m (re-implementation); section 0.04 x 0.04 m, COM at mid-length (assumed)
shank: {mass: 0.26, length: 0.2915, depth: 0.04, width: 0.04, com: 0.14575}
# foot: 0.164 kg box 0.2 x 0.1 x 0.014 m (re-implementation). heel_to_ankle 0.05 m: the 2D foot's
# 0.052/0.210 proportion (assumed); ankle_height 0.043 m: makes the standing hip height
# 0.3155 + 0.2915 + 0.043 = 0.65 m, the re-implementation's "about 0.65 m" (assumed)
foot: {mass: 0.164, length: 0.2, width: 0.1, thickness: 0.014, heel_to_ankle: 0.05, ankle_height: 0.043}
# Joint ranges: the paper says the 3D model "shares joint angle constraints with the Flame
# prototype" (values not public): we use the 2D Table 2 ranges for hip, knee and ankle and an
# assumed +-0.35 rad (20 deg) for the shared hip adduction. Soft limits are ODE stops acting as a
# spring k and damper c beyond the range (ERP = h k/(h k + c), CFM = 1/(h k + c)); k = 5000 N m/rad
# gives 0.23 deg static overshoot under 20 N m ("typically <1 deg", paper Section 2.1) (assumed gains).
hip_add_limit: {min: -0.35, max: 0.35, k: 5000, c: 50}                               # assumed
hip_limit:     {min: -1.0471975511965976, max: 1.0471975511965976, k: 5000, c: 50}   # +-pi/3 (Table 2)
knee_limit:    {min: -1.5707963267948966, max: 0, k: 5000, c: 50}                    # [-pi/2, 0] (Table 2)
ankle_limit:   {min: -0.7853981633974483, max: 0.7853981633974483, k: 5000, c: 50}   # +-pi/4 (Table 2)
# Passive ankle roll spring and damper (Flame's values not public; assumed): 30 N m/rad is about
# half of m g h (~11 kg x 9.81 x 0.5 m): the roll spring alone does not hold the walker upright,
# the hip adduction (foot placement) has to, as on Flame
ankle_roll: {k: 30, c: 0.5}
# Contact (Section 2.3): k, c per 2D contact point (heel or toe), 50000 N/m and 2500 N s/m; each
# point is two spheres at the sole corners with k/2, c/2 each (so a flat foot has 2k, as in 2D);
# mu: the 2D static 1.2 (ODE has one coefficient: sliding friction is also 1.2, not the 2D 0.6);
# sphere_radius 5 mm (assumed, small against the 0.1 m terrain spacing)
contact: {k: 50000, c: 2500, mu: 1.2, sphere_radius: 0.005}
world_erp: 0.2         # ODE default, ordinary joint rows (drift correction of the joints)
world_cfm: 1.0e-10     # ODE default for double precision
max_speed: 50                # m/s: any body faster is diverged (assumed sane bound)
max_angular_speed: 500       # rad/s: likewise
# The fast path (docs/MODEL3D.md "Speed"; the default since session 8): grid_contact takes the
# sole spheres' contacts from a closed-form sphere-vs-grid collider (the same triangulated surface
# as ODE's heightfield, but with a contact over convex edges, where ODE's collider has none),
# one_body_pelvis makes the two welded hip links one body. false/false: the original path.
grid_contact: true
one_body_pelvis: true
