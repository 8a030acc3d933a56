#include "lrwalk/walker/walker.hpp"

#include <stdexcept>

#include "lrwalk/control/genotype_io.hpp"
#include "lrwalk/trial/sensors.hpp"
#include "lrwalk/trial3d/sensors.hpp"

namespace lrwalk::walker {

const control::ChannelLayout& layout(Walker walker) {
  return walker == Walker::flame ? trial3d::sensor_layout() : trial::sensor_layout();
}

std::span<const control::ChannelLayout* const> layouts() {
  static const std::array<const control::ChannelLayout*, 2> all = {&layout(Walker::planar),
                                                                   &layout(Walker::flame)};
  return all;
}

Walker walker_of_model(const std::string& model) {
  for (const auto& [w, name] : enum_names(Walker{}))
    if (model == name) return w;
  throw std::invalid_argument("unknown model '" + model + "' (known: 2d, 3d)");
}

const control::ChannelLayout& layout_for_model(const std::string& model) {
  return layout(walker_of_model(model));
}

control::Genotype load_genotype(const std::string& path) {
  return control::load_genotype(path, layouts());
}

control::Genotype parse_genotype(const std::string& yaml_text, const std::string& name) {
  return control::parse_genotype(yaml_text, name, layouts());
}

}  // namespace lrwalk::walker
