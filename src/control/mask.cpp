#include "lrwalk/control/mask.hpp"

namespace lrwalk::control {

ConnectionMask::ConnectionMask(int num_networks, int num_inputs, bool value)
    : networks_(num_networks),
      inputs_(num_inputs),
      bits_(static_cast<std::size_t>(num_networks * num_inputs), value ? 1 : 0) {}

ConnectionMask ConnectionMask::lpd(const ChannelLayout& l) {
  ConnectionMask m(l.num_networks(), l.num_inputs(), false);
  for (int n = 0; n < l.num_networks(); ++n) {
    m.set(n, l.local_angle[n], true);
    m.set(n, l.local_rate[n], true);
    m.set(n, l.bias, true);
  }
  return m;
}

ConnectionMask ConnectionMask::fil(const ChannelLayout& l) {
  return ConnectionMask(l.num_networks(), l.num_inputs(), true);
}

int ConnectionMask::count(int n) const {
  int c = 0;
  for (int i = 0; i < inputs_; ++i) c += (*this)(n, i);
  return c;
}

int ConnectionMask::count() const {
  int c = 0;
  for (int n = 0; n < networks_; ++n) c += count(n);
  return c;
}

int ConnectionMask::count_nonlocal(const ChannelLayout& l, int n) const {
  int c = 0;
  for (int i = 0; i < inputs_; ++i) c += (*this)(n, i) && !l.is_local(n, i);
  return c;
}

int ConnectionMask::count_nonlocal(const ChannelLayout& l) const {
  int c = 0;
  for (int n = 0; n < networks_; ++n) c += count_nonlocal(l, n);
  return c;
}

bool ConnectionMask::has_all_local(const ChannelLayout& l) const {
  for (int n = 0; n < networks_; ++n)
    for (int i = 0; i < inputs_; ++i)
      if (l.is_local(n, i) && !(*this)(n, i)) return false;
  return true;
}

}  // namespace lrwalk::control
