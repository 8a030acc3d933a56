// Connection masks (Section 2.5): which inputs feed which network. LPD (local angle, local rate
// and bias per network), FIL (all inputs), and SIL/RSIL tables read from mask files laid out like
// the paper's Table 3 (one row per input, one column per network).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "lrwalk/control/layout.hpp"

namespace lrwalk::control {

/// A networks x inputs table of connections. Masked weights are exactly zero and stay zero.
class ConnectionMask {
 public:
  ConnectionMask() = default;
  ConnectionMask(int num_networks, int num_inputs, bool value);

  /// Each network: its local angle, its local rate and the bias (Section 2.5.1).
  static ConnectionMask lpd(const ChannelLayout& layout);
  /// Every input to every network (Section 2.5.2).
  static ConnectionMask fil(const ChannelLayout& layout);

  bool operator()(int network, int input) const { return bits_[index(network, input)] != 0; }
  void set(int network, int input, bool on) { bits_[index(network, input)] = on ? 1 : 0; }
  int num_networks() const { return networks_; }
  int num_inputs() const { return inputs_; }
  /// Connections of one network / of all networks.
  int count(int network) const;
  int count() const;
  /// Non-local connections (not local angle, local rate or bias) of one network / of all.
  int count_nonlocal(const ChannelLayout& layout, int network) const;
  int count_nonlocal(const ChannelLayout& layout) const;
  /// True when every local connection is present (masks must keep them).
  bool has_all_local(const ChannelLayout& layout) const;
  bool operator==(const ConnectionMask& o) const = default;

 private:
  std::size_t index(int n, int i) const { return static_cast<std::size_t>(n * inputs_ + i); }
  int networks_ = 0;
  int inputs_ = 0;
  std::vector<std::uint8_t> bits_;
};

}  // namespace lrwalk::control
