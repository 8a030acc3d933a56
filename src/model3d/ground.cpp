#include "lrwalk/model3d/ground.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

namespace lrwalk::model3d {

OdeGround::OdeGround(dSpaceID space, const terrain::Heightfield& field) {
  if (field.nx < 2 || field.ny < 2 ||
      field.z_m.size() != static_cast<std::size_t>(field.nx) * static_cast<std::size_t>(field.ny))
    throw std::invalid_argument("OdeGround: heightfield needs at least 2 x 2 samples, nx*ny heights");
  const int nx = field.nx, ny = field.ny;
  const double width = (nx - 1) * field.spacing_m;  // along world x
  const double depth = (ny - 1) * field.spacing_m;  // along world y (ODE local -z)
  // ODE sample (i, jz) sits at local z = -D/2 + jz s, i.e. world y = centre + D/2 - jz s: the
  // Heightfield's row j = ny - 1 - jz
  std::vector<double> samples(field.z_m.size());
  for (int jz = 0; jz < ny; ++jz)
    for (int i = 0; i < nx; ++i)
      samples[static_cast<std::size_t>(i + nx * jz)] = field.at(i, ny - 1 - jz);
  const auto [lo, hi] = std::minmax_element(samples.begin(), samples.end());
  const double thickness = 1.0;  // m of solid below the lowest sample

  // the data (copied), its bounds before the geom exists (ODE does not recompute them)
  data_ = dGeomHeightfieldDataCreate();
  dGeomHeightfieldDataBuildDouble(data_, samples.data(), 1, width, depth, nx, ny, 1.0, 0.0,
                                  thickness, 0);
  dGeomHeightfieldDataSetBounds(data_, *lo - thickness, *hi);
  geom_ = dCreateHeightfield(space, data_, 1);

  // Z-up world: rotate +90 deg about x, centre at the middle of the grid
  dMatrix3 R;
  dRFromAxisAndAngle(R, 1, 0, 0, std::numbers::pi / 2);
  dGeomSetRotation(geom_, R);
  dGeomSetPosition(geom_, field.x0_m + 0.5 * width, field.y0_m + 0.5 * depth, 0.0);
}

OdeGround::~OdeGround() {
  // the geom first: it refers to the data
  if (geom_) dGeomDestroy(geom_);
  if (data_) dGeomHeightfieldDataDestroy(data_);
}

bool deepest_contact(dGeomID geom, dGeomID ground, dContactGeom& out) {
  std::array<dContactGeom, 16> c{};
  const int n = dCollide(geom, ground, static_cast<int>(c.size()), c.data(), sizeof(dContactGeom));
  if (n <= 0) return false;
  int best = 0;
  for (int k = 1; k < n; ++k)
    if (c[static_cast<std::size_t>(k)].depth > c[static_cast<std::size_t>(best)].depth) best = k;
  out = c[static_cast<std::size_t>(best)];
  return true;
}

namespace {

// a triangle of the grid surface: its upward unit normal n and offset d (plane n.x = d), and its
// corners' xy, for the face test
struct GridTriangle {
  double n[3];
  double d;
  double x[3], y[3];
};

GridTriangle grid_triangle(const terrain::Heightfield& f, int i, int j, bool upper) {
  // the cell's corners P00 = (i, j) ... P11 = (i + 1, j + 1); upper: P00, P11, P01 (y - y0 > x - x0)
  const double s = f.spacing_m;
  const double x0 = f.x0_m + i * s, y0 = f.y0_m + j * s;
  const double z00 = f.at(i, j), z11 = f.at(i + 1, j + 1);
  GridTriangle t{};
  const double zc = upper ? f.at(i, j + 1) : f.at(i + 1, j);
  // normal = (P11 - P00) x (Pc - P00) for the upper triangle (Pc = P01), reversed for the lower
  const double a[3] = {s, s, z11 - z00};
  const double b[3] = {upper ? 0.0 : s, upper ? s : 0.0, zc - z00};
  double n[3] = {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
  if (!upper)
    for (double& c : n) c = -c;
  const double inv = 1.0 / std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  for (int k = 0; k < 3; ++k) t.n[k] = n[k] * inv;
  t.d = t.n[0] * x0 + t.n[1] * y0 + t.n[2] * z00;
  t.x[0] = x0;
  t.y[0] = y0;
  t.x[1] = x0 + s;
  t.y[1] = y0 + s;
  t.x[2] = upper ? x0 : x0 + s;
  t.y[2] = upper ? y0 + s : y0;
  return t;
}

// whether (px, py) lies in the triangle's xy projection (edges included, with a tolerance)
bool in_face(const GridTriangle& t, double px, double py) {
  const auto edge = [&](int a, int b) {
    return (t.x[b] - t.x[a]) * (py - t.y[a]) - (t.y[b] - t.y[a]) * (px - t.x[a]);
  };
  const double e0 = edge(0, 1), e1 = edge(1, 2), e2 = edge(2, 0);
  constexpr double tol = -1e-12;
  return (e0 >= tol && e1 >= tol && e2 >= tol) || (e0 <= -tol && e1 <= -tol && e2 <= -tol);
}

}  // namespace

bool grid_sphere_contact(const terrain::Heightfield& f, const double c[3], double r,
                         dContactGeom& out) {
  const double s = f.spacing_m;
  const double u = (c[0] - f.x0_m) / s, v = (c[1] - f.y0_m) / s;
  if (!(u >= 0.0 && v >= 0.0 && u <= f.nx - 1 && v <= f.ny - 1)) return false;
  // cells under the sphere's footprint, clamped to the grid
  const auto cell = [](double w, int n) { return std::clamp(static_cast<int>(std::floor(w)), 0, n - 2); };
  const int i_lo = cell(u - r / s, f.nx), i_hi = cell(u + r / s, f.nx);
  const int j_lo = cell(v - r / s, f.ny), j_hi = cell(v + r / s, f.ny);
  const int i_c = cell(u, f.nx), j_c = cell(v, f.ny);
  const bool upper_c = (v - j_c) > (u - i_c);
  double best_depth = -1.0;
  GridTriangle best{};
  for (int j = j_lo; j <= j_hi; ++j)
    for (int i = i_lo; i <= i_hi; ++i)
      for (const bool upper : {false, true}) {
        const GridTriangle t = grid_triangle(f, i, j, upper);
        const double dist = t.n[0] * c[0] + t.n[1] * c[1] + t.n[2] * c[2] - t.d;
        const double depth = r - dist;
        if (depth <= 0.0 || depth <= best_depth) continue;
        // the face must hold the foot of the perpendicular, except for the triangle under the
        // centre (deep penetration, or the sphere over a convex edge)
        const bool under_centre = i == i_c && j == j_c && upper == upper_c;
        if (!under_centre && !in_face(t, c[0] - dist * t.n[0], c[1] - dist * t.n[1])) continue;
        best_depth = depth;
        best = t;
      }
  if (best_depth <= 0.0) return false;
  out = dContactGeom{};
  for (int k = 0; k < 3; ++k) {
    out.normal[k] = best.n[k];
    out.pos[k] = c[k] - r * best.n[k];
  }
  out.depth = best_depth;
  out.g1 = nullptr;
  out.g2 = nullptr;
  out.side1 = out.side2 = -1;
  return true;
}

dContact soft_contact(const dContactGeom& g, double k_N_per_m, double c_Ns_per_m, double mu,
                      double dt_s) {
  dContact c{};
  const SoftRow row = soft_row(k_N_per_m, c_Ns_per_m, dt_s);
  // Approx1: friction pyramid scaled by the normal force; one mu for both directions
  c.surface.mode = dContactApprox1 | dContactSoftERP | dContactSoftCFM;
  c.surface.mu = mu;
  c.surface.soft_erp = row.erp;
  c.surface.soft_cfm = row.cfm;
  c.geom = g;
  return c;
}

void configure_world(dWorldID world, const FlameParams& p) {
  dWorldSetGravity(world, 0, 0, -p.gravity_mps2);
  dWorldSetERP(world, p.world_erp);
  dWorldSetCFM(world, p.world_cfm);
  // the ERP/CFM spring-damper equivalence needs both (ODE-NOTES.md)
  dWorldSetContactSurfaceLayer(world, 0);
  dWorldSetContactMaxCorrectingVel(world, dInfinity);
  dWorldSetAutoDisableFlag(world, 0);
}

}  // namespace lrwalk::model3d
