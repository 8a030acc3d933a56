#include "lrwalk/control/layout.hpp"

#include <algorithm>

namespace lrwalk::control {

namespace {
int find(const std::vector<std::string>& v, const std::string& name) {
  const auto it = std::find(v.begin(), v.end(), name);
  return it == v.end() ? -1 : static_cast<int>(it - v.begin());
}
}  // namespace

int ChannelLayout::input_index(const std::string& name) const { return find(inputs, name); }
int ChannelLayout::network_index(const std::string& name) const { return find(networks, name); }

bool ChannelLayout::is_local(int network, int input) const {
  return input == local_angle[network] || input == local_rate[network] || input == bias;
}

}  // namespace lrwalk::control
