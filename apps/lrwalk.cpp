// lrwalk: the command-line front end. Each subcommand lives in apps/cmd_<name>.cpp and registers
// itself through a function declared in commands.hpp; main() parses, runs and maps errors to exit
// codes (2 = bad input). Under mpirun every rank runs main() with the same command line: rank 0
// runs the command and prints, the other ranks serve its evaluations (evolve, tournament and
// eval; docs/CLUSTER.md).
#include <CLI/CLI.hpp>
#include <iostream>

#include "commands.hpp"
#include "lrwalk/core/error.hpp"
#include "lrwalk/core/simd.hpp"
#include "lrwalk/parallel/mpi_evaluator.hpp"

namespace {

namespace mpi = lrwalk::parallel::mpi;

int run(int argc, char** argv) {
  const bool worker = mpi::rank() > 0;  // only rank 0 prints usage and errors
  CLI::App app{
      "lrwalk: bipedal walking under linear reactive control (Solomon, Locascio & Hartmann "
      "2012).\nSimulate, evolve and evaluate walkers from YAML configs. See README.md and docs/."};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("lrwalk " LRWALK_VERSION) +
                                        (mpi::built_with_mpi() ? " (MPI)" : "") +
                                        "\n2D trials on SIMD lanes: " +
                                        lrwalk::core::describe(lrwalk::core::best_simd_target()) +
                                        " (--simd off: one at a time)");
  lrwalk::app::Command cmd;
  lrwalk::app::register_commands(app, cmd);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = e.get_exit_code() == 0 ? 0 : 2;
    // a worker tells rank 0 (which reports it) instead of leaving it waiting
    if (worker) return mpi::serve_failure(std::string("its command line: ") + e.what(), rc);
    app.exit(e);
    return rc;
  }
  // only these commands spread their work over ranks
  const std::string name = app.get_subcommands().front()->get_name();
  if (mpi::size() > 1 && name != "evolve" && name != "tournament" && name != "eval") {
    const std::string m = "`lrwalk " + name + "` does not run on several MPI ranks (evolve, "
                          "tournament and eval do); run it without mpirun or with -np 1";
    if (worker) return mpi::serve_failure(m, 2);
    std::cerr << "lrwalk: error: " << m << "\n";
    return 2;
  }
  const std::string who = worker ? "lrwalk (rank " + std::to_string(mpi::rank()) + ")" : "lrwalk";
  try {
    return cmd.run ? cmd.run() : 0;
  } catch (const lrwalk::InputError& e) {
    std::cerr << who << ": error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << who << ": internal error: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace

int main(int argc, char** argv) {
  // MPI when started by mpirun or srun; otherwise nothing (docs/CLUSTER.md)
  mpi::Runtime mpi_runtime(argc, argv);
  return mpi_runtime.finish(run(argc, argv));
}
