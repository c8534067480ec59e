// The Communicator's messages between ranks, over MPI (builds with STRATA_MPI=ON): the
// process's MPI session, the world and duplicated communicators, and the size() > 1 half
// of each call (communicator.cpp takes the one-rank path before calling these).
#include "parallel/communicator.hpp"

#include <climits>

namespace strata::parallel {
namespace {

bool g_active = false;

int checked_count(std::size_t bytes, const char* what) {
  if (bytes > static_cast<std::size_t>(INT_MAX)) fail("{}: message of {} bytes exceeds MPI's 2 GiB count", what, bytes);
  return static_cast<int>(bytes);
}

MPI_Op mpi_op(ReduceOp op) {
  switch (op) {
    case ReduceOp::Sum:
      return MPI_SUM;
    case ReduceOp::Min:
      return MPI_MIN;
    default:
      return MPI_MAX;
  }
}

}  // namespace

MpiSession::MpiSession(int* argc, char*** argv) {
  if (g_active || !launched_by_mpiexec()) return;
  // MPI_THREAD_MULTIPLE, not FUNNELED: strata's own MPI calls come from one thread, but
  // Debian's PT-Scotch is built with threads that call MPI while they fold the graph.
  int provided = 0;
  MPI_Init_thread(argc, argv, MPI_THREAD_MULTIPLE, &provided);
  g_active = true;
}

MpiSession::~MpiSession() {
  if (!g_active) return;
  int finalized = 0;
  MPI_Finalized(&finalized);
  if (!finalized) MPI_Finalize();
  g_active = false;
}

bool MpiSession::active() { return g_active; }

Communicator Communicator::world() {
  if (!g_active) return Communicator(MPI_COMM_NULL, 0, 1);
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  return Communicator(MPI_COMM_WORLD, rank, size);
}

Communicator Communicator::self() { return Communicator(g_active ? MPI_COMM_SELF : MPI_COMM_NULL, 0, 1); }

Communicator Communicator::single() { return Communicator(MPI_COMM_NULL, 0, 1); }

NativeComm native_comm_from_fortran(std::int64_t handle) { return MPI_Comm_f2c(static_cast<MPI_Fint>(handle)); }

Communicator Communicator::duplicate(MPI_Comm comm) {
  int initialized = 0, finalized = 0;
  MPI_Initialized(&initialized);
  MPI_Finalized(&finalized);
  if (!initialized || finalized) fail("a communicator was given, but MPI is not initialised (call MPI_Init first)");
  if (comm == MPI_COMM_NULL) fail("the communicator given is MPI_COMM_NULL");
  MPI_Comm dup = MPI_COMM_NULL;
  if (MPI_Comm_dup(comm, &dup) != MPI_SUCCESS) fail("MPI_Comm_dup failed on the communicator given");
  int rank = 0, size = 1;
  MPI_Comm_rank(dup, &rank);
  MPI_Comm_size(dup, &size);
  return Communicator(dup, rank, size, true);
}

void Communicator::release() {
  if (!owned_) return;
  int finalized = 0;
  MPI_Finalized(&finalized);
  if (!finalized) MPI_Comm_free(&comm_);
  *this = single();
}

int Communicator::ranks_on_this_node_mpi() const {
  MPI_Comm node = MPI_COMM_NULL;
  MPI_Comm_split_type(comm_, MPI_COMM_TYPE_SHARED, rank_, MPI_INFO_NULL, &node);
  int local = 1;
  MPI_Comm_size(node, &local);
  MPI_Comm_free(&node);
  return local;
}

void Communicator::ranks_barrier() const { MPI_Barrier(comm_); }

void Communicator::ranks_allreduce(std::span<double> values, ReduceOp op) const {
  MPI_Allreduce(MPI_IN_PLACE, values.data(), static_cast<int>(values.size()), MPI_DOUBLE, mpi_op(op), comm_);
}

void Communicator::ranks_allreduce(std::span<std::int64_t> values, ReduceOp op) const {
  MPI_Allreduce(MPI_IN_PLACE, values.data(), static_cast<int>(values.size()), MPI_INT64_T, mpi_op(op), comm_);
}

void Communicator::ranks_broadcast(std::vector<std::byte>& bytes, int root) const {
  std::int64_t n = static_cast<std::int64_t>(bytes.size());
  MPI_Bcast(&n, 1, MPI_INT64_T, root, comm_);
  bytes.resize(static_cast<std::size_t>(n));
  MPI_Bcast(bytes.data(), checked_count(bytes.size(), "broadcast"), MPI_BYTE, root, comm_);
}

std::vector<std::vector<std::byte>> Communicator::ranks_gather(std::span<const std::byte> bytes, int root) const {
  std::vector<std::vector<std::byte>> out;
  const int n = checked_count(bytes.size(), "gather");
  std::vector<int> counts(rank_ == root ? size_ : 0), offsets;
  MPI_Gather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, root, comm_);
  std::vector<std::byte> all;
  if (rank_ == root) {
    std::size_t total = 0;
    for (int c : counts) {
      offsets.push_back(checked_count(total, "gather"));
      total += static_cast<std::size_t>(c);
    }
    all.resize(total);
  }
  MPI_Gatherv(bytes.data(), n, MPI_BYTE, all.data(), counts.data(), offsets.data(), MPI_BYTE, root, comm_);
  if (rank_ == root)
    for (int r = 0; r < size_; ++r) out.emplace_back(all.begin() + offsets[r], all.begin() + offsets[r] + counts[r]);
  return out;
}

std::vector<std::vector<std::byte>> Communicator::ranks_alltoall(const std::vector<std::vector<std::byte>>& out) const {
  std::vector<int> send_counts(size_), send_offsets(size_), recv_counts(size_), recv_offsets(size_);
  std::size_t total = 0;
  for (int r = 0; r < size_; ++r) {
    send_counts[r] = checked_count(out[r].size(), "alltoall");
    send_offsets[r] = checked_count(total, "alltoall");
    total += out[r].size();
  }
  std::vector<std::byte> send(total);
  for (int r = 0; r < size_; ++r)
    if (!out[r].empty()) std::memcpy(send.data() + send_offsets[r], out[r].data(), out[r].size());
  MPI_Alltoall(send_counts.data(), 1, MPI_INT, recv_counts.data(), 1, MPI_INT, comm_);
  std::size_t received = 0;
  for (int r = 0; r < size_; ++r) {
    recv_offsets[r] = checked_count(received, "alltoall");
    received += static_cast<std::size_t>(recv_counts[r]);
  }
  std::vector<std::byte> recv(received);
  MPI_Alltoallv(send.data(), send_counts.data(), send_offsets.data(), MPI_BYTE, recv.data(), recv_counts.data(),
                recv_offsets.data(), MPI_BYTE, comm_);
  std::vector<std::vector<std::byte>> in(size_);
  for (int r = 0; r < size_; ++r)
    in[r].assign(recv.begin() + recv_offsets[r], recv.begin() + recv_offsets[r] + recv_counts[r]);
  return in;
}

std::vector<std::vector<std::byte>> Communicator::ranks_exchange(const std::vector<std::vector<std::byte>>& out,
                                                                 int tag) const {
  std::vector<std::int64_t> send_sizes(size_), recv_sizes(size_);
  for (int r = 0; r < size_; ++r) send_sizes[r] = static_cast<std::int64_t>(out[r].size());
  MPI_Alltoall(send_sizes.data(), 1, MPI_INT64_T, recv_sizes.data(), 1, MPI_INT64_T, comm_);
  std::vector<std::vector<std::byte>> in(size_);
  std::vector<MPI_Request> requests;
  for (int r = 0; r < size_; ++r) {
    if (r == rank_ || recv_sizes[r] == 0) continue;
    in[r].resize(static_cast<std::size_t>(recv_sizes[r]));
    requests.emplace_back();
    MPI_Irecv(in[r].data(), checked_count(in[r].size(), "exchange"), MPI_BYTE, r, tag, comm_, &requests.back());
  }
  for (int r = 0; r < size_; ++r) {
    if (r == rank_ || out[r].empty()) continue;
    requests.emplace_back();
    MPI_Isend(out[r].data(), checked_count(out[r].size(), "exchange"), MPI_BYTE, r, tag, comm_, &requests.back());
  }
  in[rank_] = out[rank_];
  MPI_Waitall(static_cast<int>(requests.size()), requests.data(), MPI_STATUSES_IGNORE);
  return in;
}

void Communicator::ranks_send(int to, int tag, std::span<const std::byte> bytes) const {
  MPI_Send(bytes.data(), checked_count(bytes.size(), "send"), MPI_BYTE, to, tag, comm_);
}

std::vector<std::byte> Communicator::ranks_receive(int from, int tag) const {
  MPI_Status status;
  MPI_Probe(from, tag, comm_, &status);
  int count = 0;
  MPI_Get_count(&status, MPI_BYTE, &count);
  std::vector<std::byte> bytes(static_cast<std::size_t>(count));
  MPI_Recv(bytes.data(), count, MPI_BYTE, status.MPI_SOURCE, tag, comm_, MPI_STATUS_IGNORE);
  return bytes;
}

}  // namespace strata::parallel
