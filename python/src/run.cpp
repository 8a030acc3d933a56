// Run directories of `lrwalk evolve` from Python: the elites of the stage a run is in, read from
// its checkpoint by the code `lrwalk elite` and --resume use (evolve/run_directory.hpp).
#include <nanobind/stl/filesystem.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/tuple.h>
#include <nanobind/stl/vector.h>

#include <filesystem>
#include <string>
#include <tuple>
#include <vector>

#include "bindings.hpp"
#include "lrwalk/evolve/run_directory.hpp"

namespace lrwalk::py {

void bind_run(nb::module_& m) {
  m.def(
      "current_elites",
      [](const std::filesystem::path& run_dir) {
        const evolve::CurrentElites c = evolve::RunDirectory(run_dir).current_elites();
        std::vector<std::tuple<long long, int, double, double, control::Genotype>> rows;
        for (const auto& e : c.elites)
          rows.emplace_back(e.generation, e.stage_generation, e.fitness_m, e.roughness, e.genotype);
        return std::make_tuple(c.stage, rows);
      },
      nb::arg("run_dir"),
      "(stage, [(generation, stage_generation, fitness_m, roughness, genotype), ...]): the elites the "
      "checkpoint of a run keeps, those of the current stage's last tournament.elites "
      "generations, oldest first. Raises InputError without a checkpoint, for a complete run, "
      "or before the stage's first elite.");
}

}  // namespace lrwalk::py
