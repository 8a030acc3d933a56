#include "lrwalk/parallel/mpi_signals.hpp"

#include <unistd.h>

#include <csignal>

namespace lrwalk::parallel::mpi {

namespace {
// the documented exception to "no global state": what a signal handler sets
volatile std::sig_atomic_t g_sigterm = 0;
extern "C" void on_sigterm_rank0(int) { g_sigterm = 1; }
extern "C" void on_sigterm_worker(int) { ::alarm(1); }
}  // namespace

SigtermWatch::SigtermWatch() {
  g_sigterm = 0;
  struct sigaction sa = {};
  sa.sa_handler = on_sigterm_rank0;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGTERM, &sa, &old_);
}

SigtermWatch::~SigtermWatch() { sigaction(SIGTERM, &old_, nullptr); }

bool SigtermWatch::raised() const { return g_sigterm != 0; }

void install_worker_sigterm() {
  struct sigaction sa = {};
  sa.sa_handler = on_sigterm_worker;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGTERM, &sa, nullptr);
}

}  // namespace lrwalk::parallel::mpi
