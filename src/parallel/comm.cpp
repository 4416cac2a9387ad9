#include "parallel/comm.hpp"

#include <mpi.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <thread>

namespace finepack::parallel {
namespace {

bool g_started = false;
int g_rank = 0, g_size = 1;

void finish() {
  int finalized = 0;
  MPI_Finalized(&finalized);
  if (!finalized) MPI_Finalize();
}

}  // namespace

void start_if_launched(int& argc, char**& argv) {
  // OpenMPI's launcher sets these in each process it starts.
  if (std::getenv("OMPI_COMM_WORLD_SIZE") == nullptr && std::getenv("PMIX_RANK") == nullptr) {
    return;
  }
  // Processes on one machine pass the copies (some 40 kB a step each way
  // on the paper's bed) through shared memory; the kernel's single-copy
  // path (CMA) took twice as long here, and fails in some containers. A
  // user's own setting wins.
  setenv("OMPI_MCA_btl_vader_single_copy_mechanism", "none", 0);
  int provided = 0;
  // Only the main thread calls MPI; OpenMP threads work between the calls.
  MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided);
  MPI_Comm_rank(MPI_COMM_WORLD, &g_rank);
  MPI_Comm_size(MPI_COMM_WORLD, &g_size);
  g_started = true;
  std::atexit(finish);
}

bool started() { return g_started; }
int rank() { return g_rank; }
int size() { return g_size; }

int size_on_this_machine() {
  if (g_size == 1) return 1;
  MPI_Comm local = MPI_COMM_NULL;
  MPI_Comm_split_type(MPI_COMM_WORLD, MPI_COMM_TYPE_SHARED, g_rank, MPI_INFO_NULL, &local);
  int count = 1;
  MPI_Comm_size(local, &count);
  MPI_Comm_free(&local);
  return count;
}

double max_of(double local) {
  if (g_size == 1) return local;
  double out = 0.0;
  MPI_Allreduce(&local, &out, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
  return out;
}

std::array<double, 2> max_of(std::array<double, 2> local) {
  if (g_size == 1) return local;
  std::array<double, 2> out{};
  MPI_Allreduce(local.data(), out.data(), 2, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
  return out;
}

double min_of(double local) {
  if (g_size == 1) return local;
  double out = 0.0;
  MPI_Allreduce(&local, &out, 1, MPI_DOUBLE, MPI_MIN, MPI_COMM_WORLD);
  return out;
}

bool any_of(bool local) {
  if (g_size == 1) return local;
  int in = local ? 1 : 0, out = 0;
  MPI_Allreduce(&in, &out, 1, MPI_INT, MPI_LOR, MPI_COMM_WORLD);
  return out != 0;
}

std::uint64_t sum_of(std::uint64_t local) {
  if (g_size == 1) return local;
  std::uint64_t out = 0;
  MPI_Allreduce(&local, &out, 1, MPI_UINT64_T, MPI_SUM, MPI_COMM_WORLD);
  return out;
}

double from_root(double value) {
  if (g_size > 1) MPI_Bcast(&value, 1, MPI_DOUBLE, 0, MPI_COMM_WORLD);
  return value;
}

std::string from_root(const std::string& value) {
  if (g_size == 1) return value;
  std::uint64_t n = value.size();
  MPI_Bcast(&n, 1, MPI_UINT64_T, 0, MPI_COMM_WORLD);
  std::string out = value;
  out.resize(n);
  MPI_Bcast(out.data(), static_cast<int>(n), MPI_CHAR, 0, MPI_COMM_WORLD);
  return out;
}

void barrier() {
  if (g_size > 1) MPI_Barrier(MPI_COMM_WORLD);
}

void abort_all(const std::string& why, int code) {
  // A fault every process meets (a bad case file) is the root's to tell:
  // the others wait a moment, and the root's abort ends them first. A
  // fault of one process alone is told by it, a second later.
  if (g_rank != 0) std::this_thread::sleep_for(std::chrono::seconds(1));
  std::fprintf(stderr, "finepack (process %d of %d): %s\n", g_rank, g_size, why.c_str());
  std::fflush(stderr);
  if (g_started) MPI_Abort(MPI_COMM_WORLD, code);
  std::exit(code);
}

Packets send_and_receive(const Packets& out) {
  if (g_size == 1) return out;
  const auto n = static_cast<std::size_t>(g_size);
  std::vector<long long> send_counts(n), recv_counts(n);
  for (std::size_t r = 0; r < n; ++r) send_counts[r] = static_cast<long long>(out[r].size());
  MPI_Alltoall(send_counts.data(), 1, MPI_LONG_LONG, recv_counts.data(), 1, MPI_LONG_LONG,
               MPI_COMM_WORLD);
  Packets in(n);
  for (std::size_t r = 0; r < n; ++r) in[r].resize(static_cast<std::size_t>(recv_counts[r]));
  send_and_receive_into(out, in);
  return in;
}

void send_and_receive_into(const Packets& out, Packets& in) {
  if (g_size == 1) {
    in = out;
    return;
  }
  const auto n = static_cast<std::size_t>(g_size);
  // Point to point: counts may pass 2^31 bytes in all, which alltoallv's
  // int displacements cannot address.
  std::vector<MPI_Request> requests;
  requests.reserve(2 * n);
  for (std::size_t r = 0; r < n; ++r) {
    if (!in[r].empty()) {
      requests.emplace_back();
      MPI_Irecv(in[r].data(), static_cast<int>(in[r].size()), MPI_BYTE, static_cast<int>(r), 7,
                MPI_COMM_WORLD, &requests.back());
    }
  }
  for (std::size_t r = 0; r < n; ++r) {
    if (!out[r].empty()) {
      requests.emplace_back();
      MPI_Isend(out[r].data(), static_cast<int>(out[r].size()), MPI_BYTE, static_cast<int>(r), 7,
                MPI_COMM_WORLD, &requests.back());
    }
  }
  MPI_Waitall(static_cast<int>(requests.size()), requests.data(), MPI_STATUSES_IGNORE);
}

Packets gather_to_root(std::span<const std::byte> mine) {
  return gather_to_root(std::vector<std::byte>(mine.begin(), mine.end()));
}

Packets gather_to_root(std::vector<std::byte>&& mine) {
  if (g_size == 1) return {std::move(mine)};
  const auto n = static_cast<std::size_t>(g_size);
  long long count = static_cast<long long>(mine.size());
  std::vector<long long> counts(n);
  MPI_Gather(&count, 1, MPI_LONG_LONG, counts.data(), 1, MPI_LONG_LONG, 0, MPI_COMM_WORLD);
  Packets in;
  if (g_rank == 0) {
    in.resize(n);
    in[0] = std::move(mine);
    std::vector<MPI_Request> requests;
    for (std::size_t r = 1; r < n; ++r) {
      in[r].resize(static_cast<std::size_t>(counts[r]));
      if (counts[r] == 0) continue;
      requests.emplace_back();
      MPI_Irecv(in[r].data(), static_cast<int>(counts[r]), MPI_BYTE, static_cast<int>(r), 8,
                MPI_COMM_WORLD, &requests.back());
    }
    MPI_Waitall(static_cast<int>(requests.size()), requests.data(), MPI_STATUSES_IGNORE);
  } else if (count > 0) {
    MPI_Send(mine.data(), static_cast<int>(count), MPI_BYTE, 0, 8, MPI_COMM_WORLD);
  }
  return in;
}

}  // namespace finepack::parallel
