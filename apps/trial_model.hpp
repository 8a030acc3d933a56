// The trial config of a genotype's model (eval, calibrate): a 2D genotype with a 3D trial config,
// or the reverse, would otherwise be reported as whatever the reader trips over first (an unknown
// key, a terrain preset of the other kind); this says that the models differ.
#pragma once

#include <string>
#include <vector>

#include "lrwalk/core/error.hpp"
#include "lrwalk/trial/trial.hpp"
#include "lrwalk/trial3d/trial3d.hpp"

namespace lrwalk::app {

/// Loads the trial config of `model` ("2d" or "3d") with load(); when that fails on a config
/// that reads as a trial config of the other model, throws an InputError saying so instead.
template <class Load>
auto load_trial_config_of_model(const std::string& model, const std::string& config,
                                const std::vector<std::string>& overrides,
                                const std::string& genotype, Load&& load) {
  try {
    return load();
  } catch (const InputError& e) {
    if (config.empty()) throw;
    const std::string other = model == "3d" ? "2d" : "3d";
    try {
      if (other == "3d") (void)trial3d::load_trial3d_config(config, overrides);
      else (void)trial::load_trial_config(config, overrides);
    } catch (const InputError&) {
      throw e;  // not the other model's config either: the first error is the one to fix
    }
    throw InputError(config, 0, "",
                     "a " + model + " trial config, as the genotype " + genotype + " is model " +
                         model,
                     "a " + other + " trial config (the genotype and the trial config are of "
                                    "different models)");
  }
}

}  // namespace lrwalk::app
