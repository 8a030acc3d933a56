// evaluate_dynamics and the mass matrices: the double instantiation of the one kernel template
// in dynamics-inl.hpp (the batched step instantiates the same template on SIMD lanes).
#include "lrwalk/model2d/dynamics.hpp"
#include "lrwalk/model2d/kinematics.hpp"

#include <hwy/highway.h>

#include "src/model2d/dynamics-inl.hpp"

namespace lrwalk::model2d {

namespace {
namespace kernel = HWY_NAMESPACE;  // the baseline target's copy of the kernels
using Mat3 = Eigen::Matrix3d;
using Mat32 = Eigen::Matrix<double, 3, 2>;
}  // namespace

void evaluate_dynamics(const Model2d& m, const terrain::Profile* ground, const Vec9& q,
                       const Vec9& qd, const Joint6& actuator_torque,
                       std::array<ContactPointState, kNumContactPoints>& contact_state, bool commit,
                       const DynamicsOptions& opt, DynamicsEval& out) {
  kernel::evaluate_dynamics_t<double>(m, ground, q, qd, actuator_torque, contact_state, commit,
                                      opt, out);
}

double ankle_x_m(const Model2d& m, const Vec9& q, int side) {
  return kernel::ankle_x_t<double>(m, q, side);
}

Mat9 mass_matrix_absolute(const Model2d& m, const Vec9& p) {
  Mat9 M = Mat9::Zero();
  M(0, 0) = M(1, 1) = m.total_mass_kg;
  using namespace kernel::dynamics_detail;
  const core::SinCos torso = core::sin_cos(p[2]);
  const P2<double> lever_torso = -m.torso_lever_kgm * P2<double>{torso.sin, -torso.cos};
  M(2, 2) = m.torso_inertia_hip_kgm2;
  M(2, 0) = M(0, 2) = -lever_torso.y;
  M(2, 1) = M(1, 2) = lever_torso.x;
  for (int side = 0; side < 2; ++side) {
    const int j = 3 + 3 * side;
    LegBlocks<double> b;
    leg_mass_blocks(m, leg_geometry(m, p[j], p[j + 1], p[j + 2]), b);
    Mat3 D;
    D << b.d00, b.d10, b.d20,  //
        b.d10, b.d11, b.d21,   //
        b.d20, b.d21, b.d22;
    Mat32 C;
    C << b.cx[0], b.cy[0],  //
        b.cx[1], b.cy[1],   //
        b.cx[2], b.cy[2];
    M.block<3, 3>(j, j) = D;
    M.block<3, 2>(j, 0) = C;
    M.block<2, 3>(0, j) = C.transpose();
  }
  return M;
}

Mat9 mass_matrix(const Model2d& m, const Vec9& q) {
  // B: dp/dq, constant (absolute_from_relative is linear)
  Mat9 B;
  for (int i = 0; i < 9; ++i) B.col(i) = absolute_from_relative(Vec9::Unit(i));
  return B.transpose() * mass_matrix_absolute(m, absolute_from_relative(q)) * B;
}

}  // namespace lrwalk::model2d
