// Genotype files: human-readable, self-describing YAML, validated on load with located errors.
//
//   lrwalk_genotype: 1
//   model: 2d                      # the channel layout (inputs, networks) of this model
//   mask: lpd                      # lpd | fil | mask file (configs/masks/*.yaml) | custom
//   output_scale: 100              # N m (torque) or rad (angle) per unit of network output
//   output: torque                 # torque | angle
//   gait_initiation: true
//   t_init: 1.2                    # s, in [0, 2]
//   learning_rates: {upper_body: 1.0, inter_leg: 1.0, ...}
//   normalisation: {phi_b: {scale: 2.0, shift: 0.0}, ...}   # Eq. 7, every input but bias
//   walk: {upper_body: {phi_b: 600.0, dphi_b: 45.0, bias: 12.0}, ...}   # W_walk, connected only
//   init: {...}                    # W_init, same shape (when gait_initiation)
//   pd_gains: {upper_body: {kp: 300, kd: 15}, ...}           # angle output only
//
// The inputs listed under `walk` are the connections: the file defines its own mask, and a mask
// name other than `custom` must match it.
#pragma once

#include <span>
#include <string>

#include "lrwalk/control/genotype.hpp"

namespace lrwalk::control {

/// The layouts a genotype file's `model:` may name (control knows no walker: the walker
/// registry, walker/walker.hpp, passes those of every walker; an MPI worker its runner's).
using KnownLayouts = std::span<const ChannelLayout* const>;

/// Loads and validates a genotype file. Throws InputError naming file, line and key.
Genotype load_genotype(const std::string& path, KnownLayouts layouts);
/// Parses genotype YAML text (name used in messages).
Genotype parse_genotype(const std::string& yaml_text, const std::string& name,
                        KnownLayouts layouts);
/// The genotype as YAML text (round-trips bit-exactly through parse_genotype).
std::string genotype_to_yaml(const Genotype& g);
/// The name a genotype file's mask line gives `mask` so that the file loads from any working
/// directory: a built-in or shipped mask keeps its name (a path to a shipped mask with the same
/// connections becomes its name); any other mask file becomes `custom`, whose connections are the
/// keys under `walk`. Idempotent. Reads the shipped mask file only when `name` is a path, so a
/// stage resolves its mask's name once (evolve/experiment.cpp) and every genotype write after it
/// is a string compare.
std::string portable_mask_name(const std::string& name, const ConnectionMask& mask,
                               const ChannelLayout& layout);
/// Writes a genotype file atomically.
void save_genotype(const Genotype& g, const std::string& path);

/// Loads a mask file: a table laid out like the paper's Table 3,
///   mask: {phi_b: [1, 0, 1, 0, 1, 0], ...}   # one row per input, one 0/1 per network
/// with an optional `model: 2d` (default) and `networks: [...]` header naming the columns.
ConnectionMask load_mask(const std::string& path, const ChannelLayout& layout);
/// A mask as YAML text in the same layout.
std::string mask_to_yaml(const ConnectionMask& mask, const ChannelLayout& layout,
                         const std::string& comment = "");
/// Resolves a mask name: lpd, fil, or a mask file path or name under configs/masks/.
ConnectionMask mask_by_name(const std::string& name, const ChannelLayout& layout);

}  // namespace lrwalk::control
