// The World without MPI (RBCVR_MPI off or MPI not found): one process, rank 0
// of 1. Point-to-point messages have no one to go to.
#ifndef RBCVR_HAVE_MPI
#include <cstdio>
#include <cstdlib>

#include "host_sw/common/error.hpp"
#include "host_sw/scale/world.hpp"

namespace rbcvr::scale {

bool mpi_built() { return false; }
bool mpi_active() { return false; }
int rank() { return 0; }
int size() { return 1; }
void start(int&, char**&) {}
void finish() {}
void abort_all(int code) {
  std::fflush(stdout);
  std::fflush(stderr);
  std::_Exit(code);
}
std::vector<std::vector<uint8_t>> gather_to_root(const std::vector<uint8_t>& bytes) { return {bytes}; }
std::vector<uint8_t> broadcast_from_root(const std::vector<uint8_t>& bytes) { return bytes; }
uint64_t sum_all(uint64_t v) { return v; }
uint64_t max_all(uint64_t v) { return v; }
void send_bytes(int, int, const std::vector<uint8_t>&) { throw Error("scale: no other rank (built without MPI)"); }
int receive_bytes(int, int, std::vector<uint8_t>&) { throw Error("scale: no other rank (built without MPI)"); }
bool try_receive_bytes(int, std::vector<uint8_t>&, int&) { return false; }

}  // namespace rbcvr::scale
#endif  // RBCVR_HAVE_MPI
