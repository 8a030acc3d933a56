#include "lrwalk/model2d/energy.hpp"

namespace lrwalk::model2d {

EnergyMomentum energy_momentum(const Model2d& model, const Vec9& q, const Vec9& qd) {
  const auto& par = model.params;
  const BodyInertia bodies = body_inertia(par);
  const auto& mass = bodies.mass_kg;
  const auto& inertia = bodies.inertia_kgm2;
  const Kinematics k = forward_kinematics(model, q, qd);
  EnergyMomentum e{0.0, 0.0, Vec2::Zero(), 0.0, Vec2::Zero()};
  for (int i = 0; i < 7; ++i) {
    e.kinetic_J += 0.5 * mass[i] * k.com_velocity[i].squaredNorm() +
                   0.5 * inertia[i] * k.angular_velocity[i] * k.angular_velocity[i];
    e.potential_J += mass[i] * par.gravity_mps2 * k.com[i].y();
    e.momentum_kgmps += mass[i] * k.com_velocity[i];
    e.com_m += mass[i] * k.com[i];
  }
  e.com_m /= model.total_mass_kg;
  for (int i = 0; i < 7; ++i) {
    const Vec2 r = k.com[i] - e.com_m;
    const Vec2& v = k.com_velocity[i];
    e.angular_momentum_com_kgm2ps +=
        mass[i] * (r.x() * v.y() - r.y() * v.x()) + inertia[i] * k.angular_velocity[i];
  }
  return e;
}

}  // namespace lrwalk::model2d
