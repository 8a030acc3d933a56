// Positions of points of the walker computed from its coordinates alone (no dynamics). Each is
// the double instantiation of a lane template of dynamics-inl.hpp, which the batched step also
// evaluates on SIMD lanes (model2d/batch.hpp), so both give the same bits.
#pragma once

#include "lrwalk/model2d/model.hpp"

namespace lrwalk::model2d {

/// The x of the ankle of leg `side` (0 left, 1 right): hip x plus the horizontal projections of
/// the thigh and the shank, m.
double ankle_x_m(const Model2d& model, const Vec9& q, int side);

}  // namespace lrwalk::model2d
