// Whether the processes of an MPI job still live, as rank 0 checks them between messages (a
// worker on its own host that is gone is reported by name; docs/CLUSTER.md "Faults"). Plain
// POSIX and /proc: no MPI in it.
#pragma once

#include <string>

namespace lrwalk::parallel::mpi {

/// This host's name ("?" when unknown).
std::string host_name();
/// The kernel boot and pid namespace of this process: processes with the same one see each
/// other's pids (same machine, same container); empty when unknown.
std::string pid_space();
/// True when process `pid` of this host has ended (gone, or a zombie not yet reaped).
bool process_gone(long pid);

}  // namespace lrwalk::parallel::mpi
