// The ground of a 3D trial in ODE: a terrain::Heightfield as an ODE heightfield geom, and the
// foot-ground contact (a soft contact whose ERP/CFM are the paper's spring and damper).
// FlameWorld uses these; tests use them to check the contact on a plain box.
#pragma once

#include <ode/ode.h>

#include "lrwalk/model3d/params.hpp"
#include "lrwalk/terrain/heightfield.hpp"

namespace lrwalk::model3d {

/// An ODE heightfield geom holding its own copy of the samples. Sample (i, j) of the Heightfield
/// (x = x0 + i s, y = y0 + j s) is ODE sample (i, ny - 1 - j) of a field rotated +90 deg about x
/// (ODE's local +y up becomes world +z, local +z becomes world -y), centred at the grid's middle.
/// Outside the grid there is no ground (no contacts).
class OdeGround {
 public:
  OdeGround(dSpaceID space, const terrain::Heightfield& field);
  ~OdeGround();
  OdeGround(const OdeGround&) = delete;
  OdeGround& operator=(const OdeGround&) = delete;
  dGeomID geom() const { return geom_; }

 private:
  dHeightfieldDataID data_ = nullptr;
  dGeomID geom_ = nullptr;
};

/// The deepest contact of a (small) geom with the ground, if any: one contact per sphere keeps
/// the contact stiffness per sphere well defined.
bool deepest_contact(dGeomID geom, dGeomID ground, dContactGeom& out);

/// The deepest contact of a sphere (centre, radius) with the heightfield's surface as ODE
/// triangulates it (each cell split along its (i, j)-(i+1, j+1) diagonal), in closed form: the
/// face contact of every triangle under the sphere's footprint whose plane the sphere reaches
/// and whose face holds the foot of the perpendicular from the centre (ODE's pass over triangle
/// planes), deepest first; if none holds it, the triangle under the centre. The contact is ODE's
/// sphere-plane one (normal out of the ground, position centre - radius normal, depth radius
/// minus the centre's distance to the plane) with g1 = sphere (body 1) and g2 = 0. No contact
/// outside the grid. Used instead of dCollide by the fast path (FlameParams::grid_contact).
bool grid_sphere_contact(const terrain::Heightfield& field, const double centre[3], double radius_m,
                         dContactGeom& out);

/// The soft contact joint data for one contact point carrying spring k and damper c with
/// Coulomb friction mu (dContactApprox1: the friction bound is mu times the normal force).
dContact soft_contact(const dContactGeom& g, double k_N_per_m, double c_Ns_per_m, double mu,
                      double dt_s);

/// World settings under which ERP/CFM equal the spring-damper exactly: contact surface layer 0,
/// maximum correcting velocity infinite; gravity -g z; joint ERP/CFM.
void configure_world(dWorldID world, const FlameParams& p);

}  // namespace lrwalk::model3d
