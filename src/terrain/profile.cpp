#include "lrwalk/terrain/profile.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace lrwalk::terrain {

Profile::Profile(double x0_m, double dx_m, std::vector<double> heights_m)
    : x0_(x0_m), dx_(dx_m), inv_dx_(1.0 / dx_m), heights_(std::move(heights_m)) {
  if (!(dx_m > 0.0)) throw std::invalid_argument("terrain profile spacing must be > 0");
  if (heights_.empty()) return;
  last_u_ = static_cast<double>(heights_.size() - 1);
  // the highest point bounds every segment; a NaN height makes the bound NaN, which no point
  // is above, so that contact is then always checked
  max_height_ = heights_[0];
  for (const double h : heights_) {
    if (std::isnan(h)) {
      max_height_ = h;
      break;
    }
    max_height_ = std::max(max_height_, h);
  }
}

Profile Profile::flat(double y_m) { return Profile(0.0, 1.0, {y_m}); }

double Profile::x_end_m() const {
  return heights_.empty() ? x0_ : x0_ + dx_ * static_cast<double>(heights_.size() - 1);
}

}  // namespace lrwalk::terrain
