#include "lrwalk/parallel/mpi_transport.hpp"

#ifdef LRWALK_HAVE_MPI
#include <mpi.h>

namespace lrwalk::parallel::mpi {

namespace {
// every lrwalk message uses this tag; its first byte says what it is (wire::MessageType)
constexpr int kTag = 4207;
}  // namespace

bool send_bytes(int dest, const std::vector<char>& m, double timeout_s) {
  MPI_Request req;
  if (MPI_Isend(m.data(), static_cast<int>(m.size()), MPI_BYTE, dest, kTag, MPI_COMM_WORLD,
                &req) != MPI_SUCCESS)
    return false;
  const auto t0 = Clock::now();
  for (;;) {
    int done = 0;
    if (MPI_Test(&req, &done, MPI_STATUS_IGNORE) != MPI_SUCCESS) return false;
    if (done) return true;
    if (seconds_since(t0) > timeout_s) {
      MPI_Cancel(&req);
      MPI_Request_free(&req);
      return false;
    }
    nap();
  }
}

bool try_receive(int source, std::vector<char>& bytes, int& from) {
  int flag = 0;
  MPI_Status st;
  if (MPI_Iprobe(source == kAnyRank ? MPI_ANY_SOURCE : source, kTag, MPI_COMM_WORLD, &flag,
                 &st) != MPI_SUCCESS ||
      !flag)
    return false;
  int n = 0;
  MPI_Get_count(&st, MPI_BYTE, &n);
  bytes.resize(static_cast<std::size_t>(n));
  from = st.MPI_SOURCE;
  return MPI_Recv(bytes.data(), n, MPI_BYTE, from, kTag, MPI_COMM_WORLD, MPI_STATUS_IGNORE) ==
         MPI_SUCCESS;
}

std::vector<char> receive_from_root() {
  std::vector<char> bytes;
  int from = -1;
  Backoff backoff;
  while (!try_receive(0, bytes, from)) backoff.idle();
  return bytes;
}

}  // namespace lrwalk::parallel::mpi

#endif  // LRWALK_HAVE_MPI
