// Liveness and signals of an MPI job (parallel/mpi_liveness, parallel/mpi_signals), without MPI:
// a process that ended is gone (zombie or reaped), a live one is not; a SigtermWatch turns SIGTERM
// into a flag for as long as it exists and then restores what was there.
#include "lrwalk/parallel/mpi_liveness.hpp"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include "lrwalk/parallel/mpi_signals.hpp"

namespace lrwalk::parallel::mpi {
namespace {

TEST(MpiLiveness, AProcessThatEndedIsGoneALiveOneIsNot) {
  EXPECT_FALSE(process_gone(::getpid()));
  EXPECT_FALSE(process_gone(::getppid()));
  const pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  // a zombie until reaped: gone already
  for (int k = 0; k < 2000 && !process_gone(child); ++k) ::usleep(1000);
  EXPECT_TRUE(process_gone(child)) << "zombie";
  ::waitpid(child, nullptr, 0);
  EXPECT_TRUE(process_gone(child)) << "reaped";
  EXPECT_FALSE(host_name().empty());
  EXPECT_FALSE(pid_space().empty()) << "Linux: boot id and pid namespace";
  EXPECT_EQ(pid_space(), pid_space());
}

TEST(MpiSignals, ASigtermWatchNotesSigtermAndRestoresTheDispositionAfter) {
  struct sigaction before = {};
  sigaction(SIGTERM, nullptr, &before);
  {
    SigtermWatch watch;
    EXPECT_FALSE(watch.raised());
    ::raise(SIGTERM);
    EXPECT_TRUE(watch.raised()) << "noted, and the process lives on";
  }
  struct sigaction after = {};
  sigaction(SIGTERM, nullptr, &after);
  EXPECT_EQ(after.sa_handler, before.sa_handler);
  SigtermWatch fresh;
  EXPECT_FALSE(fresh.raised()) << "each watch starts clear";
}

}  // namespace
}  // namespace lrwalk::parallel::mpi
