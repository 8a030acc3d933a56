// lrwalk._core: the extension module under the Python package lrwalk (python/lrwalk/).
#include "bindings.hpp"

#include "lrwalk/core/error.hpp"

NB_MODULE(_core, m) {
  m.doc() = "lrwalk's C++ core: genotypes, batch evaluation, single trials and run directories (see lrwalk).";
  nanobind::exception<lrwalk::InputError>(m, "InputError", PyExc_ValueError);
  lrwalk::py::bind_genotype(m);
  lrwalk::py::bind_evaluate(m);
  lrwalk::py::bind_simulate(m);
  lrwalk::py::bind_planar7(m);
  lrwalk::py::bind_run(m);
}
