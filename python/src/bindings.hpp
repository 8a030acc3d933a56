// The pieces of the extension module lrwalk._core (docs/PYTHON.md) and the helpers they share.
// Every function calls the library the command line calls: no trial or evaluator code here.
#pragma once

#include <nanobind/nanobind.h>
#include <nanobind/ndarray.h>

#include <cstddef>
#include <utility>
#include <vector>

#include "lrwalk/trial/trial.hpp"

namespace lrwalk::py {

namespace nb = nanobind;

void bind_genotype(nb::module_& m);
void bind_evaluate(nb::module_& m);
void bind_simulate(nb::module_& m);
void bind_planar7(nb::module_& m);
void bind_run(nb::module_& m);

/// A numpy array that owns the vector's data (moved in), with the given shape.
template <class T>
nb::ndarray<nb::numpy, T> to_numpy(std::vector<T>&& data, std::vector<std::size_t> shape) {
  auto* owned = new std::vector<T>(std::move(data));
  nb::capsule owner(owned, [](void* p) noexcept { delete static_cast<std::vector<T>*>(p); });
  return nb::ndarray<nb::numpy, T>(owned->data(), shape.size(), shape.data(), owner);
}

/// The outcomes of trials as a dict of equally long 1-D arrays (column name -> values), in the
/// order and with the names of `lrwalk eval`'s trials CSV; end_reason as int8 codes of
/// trial::EndReason (the names: end_reason_names()).
nb::dict outcome_columns(const std::vector<trial::TrialOutcome>& outcomes);

}  // namespace lrwalk::py
