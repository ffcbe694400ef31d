// The World over MPI (built when RBCVR_MPI is on and CMake found MPI).
#ifdef RBCVR_HAVE_MPI
#include <mpi.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <thread>

#include "host_sw/common/error.hpp"
#include "host_sw/scale/world.hpp"

namespace rbcvr::scale {
namespace {

bool g_active = false;
int g_rank = 0, g_size = 1;

// A launcher (mpirun, srun with PMIx/PMI) names the rank in the environment.
bool launched_by_mpi() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK"})
    if (std::getenv(v)) return true;
  return false;
}

void check(int rc, const char* what) {
  if (rc != MPI_SUCCESS) throw Error(std::string("MPI: ") + what + " failed (code " + std::to_string(rc) + ")");
}

// Sizes travel as 64-bit counts; MPI's counts are int, so long messages go
// in pieces of at most 1 GiB.
constexpr size_t kPiece = size_t(1) << 30;

}  // namespace

bool mpi_built() { return true; }
bool mpi_active() { return g_active; }
int rank() { return g_rank; }
int size() { return g_size; }

void start(int& argc, char**& argv) {
  if (!launched_by_mpi()) return;
  // Only the main thread calls MPI (the queue's worker thread on rank 0 does not).
  int provided = 0;
  check(MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided), "MPI_Init_thread");
  g_active = true;
  MPI_Comm_rank(MPI_COMM_WORLD, &g_rank);
  MPI_Comm_size(MPI_COMM_WORLD, &g_size);
}

void finish() {
  if (g_active) MPI_Finalize();
  g_active = false;
}

void abort_all(int code) {
  std::fflush(stdout);
  std::fflush(stderr);
  if (g_active && g_size > 1) MPI_Abort(MPI_COMM_WORLD, code);
  std::_Exit(code);
}

static void send_raw(int to, int tag, const std::vector<uint8_t>& bytes) {
  const uint64_t n = bytes.size();
  check(MPI_Send(&n, 1, MPI_UINT64_T, to, tag, MPI_COMM_WORLD), "MPI_Send");
  for (size_t at = 0; at < bytes.size(); at += kPiece) {
    const int piece = int(std::min(kPiece, bytes.size() - at));
    check(MPI_Send(bytes.data() + at, piece, MPI_BYTE, to, tag, MPI_COMM_WORLD), "MPI_Send");
  }
}

static void receive_rest(int from, int tag, std::vector<uint8_t>& bytes) {
  uint64_t n = 0;
  check(MPI_Recv(&n, 1, MPI_UINT64_T, from, tag, MPI_COMM_WORLD, MPI_STATUS_IGNORE), "MPI_Recv");
  bytes.resize(n);
  for (size_t at = 0; at < n; at += kPiece) {
    const int piece = int(std::min<uint64_t>(kPiece, n - at));
    check(MPI_Recv(bytes.data() + at, piece, MPI_BYTE, from, tag, MPI_COMM_WORLD, MPI_STATUS_IGNORE), "MPI_Recv");
  }
}

void send_bytes(int to, int tag, const std::vector<uint8_t>& bytes) { send_raw(to, tag, bytes); }

bool try_receive_bytes(int tag, std::vector<uint8_t>& bytes, int& from) {
  int flag = 0;
  MPI_Status st;
  check(MPI_Iprobe(MPI_ANY_SOURCE, tag, MPI_COMM_WORLD, &flag, &st), "MPI_Iprobe");
  if (!flag) return false;
  from = st.MPI_SOURCE;
  receive_rest(from, tag, bytes);  // the count is here; its pieces follow from the same sender
  return true;
}

int receive_bytes(int from, int tag, std::vector<uint8_t>& bytes) {
  const int src = from < 0 ? MPI_ANY_SOURCE : from;
  for (;;) {
    int flag = 0;
    MPI_Status st;
    check(MPI_Iprobe(src, tag, MPI_COMM_WORLD, &flag, &st), "MPI_Iprobe");
    if (flag) {
      receive_rest(st.MPI_SOURCE, tag, bytes);
      return st.MPI_SOURCE;
    }
    std::this_thread::sleep_for(std::chrono::microseconds(200));
  }
}

std::vector<std::vector<uint8_t>> gather_to_root(const std::vector<uint8_t>& bytes) {
  constexpr int kTag = 9001;
  std::vector<std::vector<uint8_t>> all;
  if (g_size == 1 || !g_active) {
    all.push_back(bytes);
    return all;
  }
  if (g_rank != 0) {
    send_raw(0, kTag, bytes);
    return all;
  }
  all.resize(size_t(g_size));
  all[0] = bytes;
  for (int r = 1; r < g_size; ++r) receive_bytes(r, kTag, all[size_t(r)]);
  return all;
}

std::vector<uint8_t> broadcast_from_root(const std::vector<uint8_t>& bytes) {
  if (g_size == 1 || !g_active) return bytes;
  uint64_t n = bytes.size();
  check(MPI_Bcast(&n, 1, MPI_UINT64_T, 0, MPI_COMM_WORLD), "MPI_Bcast");
  std::vector<uint8_t> out = g_rank == 0 ? bytes : std::vector<uint8_t>(n);
  for (size_t at = 0; at < n; at += kPiece) {
    const int piece = int(std::min<uint64_t>(kPiece, n - at));
    check(MPI_Bcast(out.data() + at, piece, MPI_BYTE, 0, MPI_COMM_WORLD), "MPI_Bcast");
  }
  return out;
}

uint64_t sum_all(uint64_t v) {
  if (!g_active) return v;
  uint64_t out = 0;
  check(MPI_Allreduce(&v, &out, 1, MPI_UINT64_T, MPI_SUM, MPI_COMM_WORLD), "MPI_Allreduce");
  return out;
}

uint64_t max_all(uint64_t v) {
  if (!g_active) return v;
  uint64_t out = 0;
  check(MPI_Allreduce(&v, &out, 1, MPI_UINT64_T, MPI_MAX, MPI_COMM_WORLD), "MPI_Allreduce");
  return out;
}

}  // namespace rbcvr::scale
#endif  // RBCVR_HAVE_MPI
