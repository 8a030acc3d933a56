// Energy and momentum of the 2D walker, computed body by body from the forward kinematics
// (independently of the mass matrix), for invariant tests and output.
#pragma once

#include "lrwalk/model2d/model.hpp"

namespace lrwalk::model2d {

struct EnergyMomentum {
  double kinetic_J;
  double potential_J;          ///< gravity, zero at y = 0
  Vec2 momentum_kgmps;         ///< linear momentum
  double angular_momentum_com_kgm2ps;  ///< about the centre of mass
  Vec2 com_m;                  ///< centre of mass of the whole walker
};

EnergyMomentum energy_momentum(const Model2d& model, const Vec9& q, const Vec9& qd);

}  // namespace lrwalk::model2d
