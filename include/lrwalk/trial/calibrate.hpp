// Calibration of the input normalisation (Appendix B, Eq. 7): "these parameters were determined
// based on the minimum and maximum state values measured during a single fitness evaluation (in
// which a fall did not occur)".
#pragma once

#include <cstdint>
#include <vector>

#include "lrwalk/control/genotype.hpp"
#include "lrwalk/trial/trial.hpp"

namespace lrwalk::trial {

/// What a calibration measured.
struct Calibration {
  bool found = false;          ///< a non-falling trial was found
  int trial_index = -1;        ///< its index (terrain stream {seed, index})
  std::vector<double> lo, hi;  ///< min and max of every raw input over that trial
  control::Genotype genotype;  ///< the input genotype with the new normalisation and its weights
                               ///< re-expressed so that it computes the same torques
};

/// Runs trials 0, 1, ... (up to max_trials) until one does not fall, records the range of every
/// sensor channel over it, maps each range onto [-1, 1] and re-expresses the weights
/// (control::renormalise_weights) so the controller's behaviour is unchanged.
Calibration calibrate(const control::Genotype& genotype, const TrialConfig& config,
                      std::uint64_t seed, int max_trials);

}  // namespace lrwalk::trial
