// The vocabulary shared by a walker model and the linear reactive controller: named sensor
// channels (network inputs) and named networks (actuators), and which inputs are each network's
// local angle and rate. A model publishes its layout (trial/sensors.hpp: 16 inputs, 6
// networks; the 3D model: 28 inputs, 7 networks); the controller only ever sees a layout and a
// vector of raw sensor values in its order. Paper Sections 2.4-2.5, Appendix B.
#pragma once

#include <string>
#include <vector>

namespace lrwalk::control {

/// Sensor channels and networks of one walker.
struct ChannelLayout {
  std::string model;                 ///< "2d" or "3d"
  std::vector<std::string> inputs;   ///< input names, e.g. phi_b, dphi_b, DS, bias
  std::vector<std::string> networks; ///< network names, e.g. upper_body, inter_leg
  std::vector<int> local_angle;      ///< per network: index of its local angle input
  std::vector<int> local_rate;       ///< per network: index of its local rate input
  /// Per network: +1 if a positive network output drives its local angle up, -1 if it drives it
  /// down. Network 1 (upper body) acts on the torso only through the stance hip's reaction, so a
  /// positive output turns the torso clockwise (phi_b down): -1 there, +1 elsewhere. Used to
  /// build PD-equivalent weights and the angle-output PD law.
  std::vector<int> drive_sign;
  int bias = -1;                     ///< index of the constant bias input (raw value 1)
  int double_stance = -1;            ///< index of the double-stance flag input (raw 0 or 1)
  /// Eq. 6: network isolated[k].first has network isolated[k].second's output subtracted.
  std::vector<std::pair<int, int>> isolated;

  int num_inputs() const { return static_cast<int>(inputs.size()); }
  int num_networks() const { return static_cast<int>(networks.size()); }
  /// Index of a named input or network; -1 when absent.
  int input_index(const std::string& name) const;
  int network_index(const std::string& name) const;
  /// True for the connections pruning may never remove: local angle, local rate, bias.
  bool is_local(int network, int input) const;
};

}  // namespace lrwalk::control
