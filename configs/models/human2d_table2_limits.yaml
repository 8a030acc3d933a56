# The planar seven-link human model with Table 2's joint-limit gains as printed (N m/rad,
# N m s/rad): lrwalk's defaults before session 3, 10x softer than human2d.yaml. Under walking
# loads the knee then sinks 8-22 deg into its hyperextension limit (docs/REPRODUCTION.md).
# Everything else as in human2d.yaml (Table 1, Section 2.3).
# Units: kg, m, kg m^2, rad, N m/rad, N m s/rad, N/m, N s/m. Centres of mass are measured from the
# parent (proximal) joint; inertias are about the centre of mass.
torso:   {mass: 47.5, com: 0.316, inertia: 2.966}          # the length plays no role (Table 1)
thigh:   {mass: 7.00, length: 0.430, com: 0.186, inertia: 0.134}
shank:   {mass: 3.26, length: 0.430, com: 0.186, inertia: 0.055}
# foot: heel-to-toe 0.210, heel-to-instep 0.052, instep-to-ankle 0.068 (Table 1); its centre of
# mass is the centroid of the heel-toe-ankle triangle, 0.057 m from the ankle
foot:    {mass: 1.02, length: 0.210, heel_to_instep: 0.052, ankle_height: 0.068, inertia: 0.005}
gravity: 9.81
hip_limit:   {min: -1.0471975511965976, max: 1.0471975511965976, kp: 100, kd: 5}     # +-pi/3
knee_limit:  {min: -1.5707963267948966, max: 0, kp: 300, kd: 15}                      # [-pi/2, 0]
ankle_limit: {min: -0.7853981633974483, max: 0.7853981633974483, kp: 5, kd: 0.25}     # +-pi/4
contact: {k: 50000, c: 2500, kt: 50000, ct: 2500, mu_static: 1.2, mu_kinetic: 0.6}
