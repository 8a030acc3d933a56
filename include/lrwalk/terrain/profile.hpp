// A 2D terrain profile: heights on a regular x grid, linear between points (Section 2.2).
#pragma once

#include <cstddef>
#include <vector>

namespace lrwalk::terrain {

/// Height, slope and the local frame of the ground under one x.
struct GroundPoint {
  double height_m;  ///< y of the ground at x
  double slope;     ///< dy/dx of the segment under x
};

/// Heights y_i at x_i = x0 + i*dx. Left of x0 and right of the last point the ground continues
/// flat at the end height. An empty profile is flat ground at y = 0.
class Profile {
 public:
  Profile() = default;
  Profile(double x0_m, double dx_m, std::vector<double> heights_m);

  /// Flat ground at height y.
  static Profile flat(double y_m = 0.0);

  /// Height and slope of the segment under x (linear interpolation between points).
  GroundPoint at(double x_m) const {
    if (heights_.size() < 2) return {heights_.empty() ? 0.0 : heights_[0], 0.0};
    const double u = (x_m - x0_) * inv_dx_;
    if (!(u >= 0.0)) return {heights_.front(), 0.0};  // also catches NaN
    if (!(u < last_u_)) return {heights_.back(), 0.0};
    // 0 <= u < size - 1: the segment index fits the signed conversions (one instruction each)
    const auto k = static_cast<std::ptrdiff_t>(u);
    const auto i = static_cast<std::size_t>(k);
    const double f = u - static_cast<double>(k);
    const double slope = (heights_[i + 1] - heights_[i]) * inv_dx_;
    return {heights_[i] + f * (heights_[i + 1] - heights_[i]), slope};
  }
  double height(double x_m) const { return at(x_m).height_m; }
  /// The highest ground anywhere (m): a point above it cannot touch the ground.
  double max_height_m() const { return max_height_; }

  double x0_m() const { return x0_; }
  double dx_m() const { return dx_; }
  double x_end_m() const;
  const std::vector<double>& heights_m() const { return heights_; }

 private:
  double x0_ = 0.0;
  double dx_ = 0.1;
  double inv_dx_ = 10.0;
  double max_height_ = 0.0;
  double last_u_ = 0.0;  // index of the last point, size - 1 (as a double)
  std::vector<double> heights_;
};

}  // namespace lrwalk::terrain
