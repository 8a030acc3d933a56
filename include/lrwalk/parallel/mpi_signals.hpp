// SIGTERM in an MPI job (docs/CLUSTER.md "Faults"). On rank 0 it means the launcher (mpirun, the
// scheduler) is ending the job, typically because a rank died: a SigtermWatch notes it, so that
// the polling loop can say so before the SIGKILL that follows (Open MPI waits 1 s,
// odls_base_sigkill_timeout; Slurm KillWait). On a worker it starts a one-second grace period,
// so that rank 0 still finds the rank that died first, not the ones mpirun is now terminating.
#pragma once

#include <signal.h>

namespace lrwalk::parallel::mpi {

/// While it exists, SIGTERM sets a flag instead of ending the process; the previous disposition
/// comes back when it goes. The flag is the one process-wide variable of the library (a signal
/// handler can reach nothing else; docs/ARCHITECTURE.md "Conventions"); one watch at a time.
class SigtermWatch {
 public:
  SigtermWatch();
  ~SigtermWatch();
  SigtermWatch(const SigtermWatch&) = delete;
  SigtermWatch& operator=(const SigtermWatch&) = delete;
  /// A SIGTERM arrived since the watch began.
  bool raised() const;

 private:
  struct sigaction old_ = {};
};

/// A worker's SIGTERM: live on for a second (until SIGKILL or this alarm).
void install_worker_sigterm();

}  // namespace lrwalk::parallel::mpi
