// The Communicator's calls as every build has them: the one-rank path of each, and the
// fault agreement. The messages between ranks are communicator_mpi.cpp's (builds with MPI
// only: without it no communicator has more than one rank, so `if constexpr` drops those
// branches, and with them the arguments only they use: [[maybe_unused]]).
#include "parallel/communicator.hpp"

#include <algorithm>
#include <cstdlib>
#include <thread>

#include "core/parallel.hpp"

namespace strata::parallel {

bool MpiSession::launched_by_mpiexec() {
  return std::getenv("OMPI_COMM_WORLD_SIZE") != nullptr || std::getenv("PMIX_RANK") != nullptr ||
         std::getenv("PMI_RANK") != nullptr;
}

int MpiSession::launched_ranks() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE"})
    if (const char* v = std::getenv(name)) return std::max(0, std::atoi(v));
  return 0;
}

RemoteError::RemoteError(int origin, std::string message) : Error(std::move(message)), origin_(origin) {}

int Communicator::ranks_on_this_node() const {
  if constexpr (kBuiltWithMpi)
    if (size_ > 1) return ranks_on_this_node_mpi();
  return 1;
}

int default_thread_count(const Communicator& comm) {
  const int cores = cores_available(), local = comm.ranks_on_this_node();
  const int machine = std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  if (cores < machine) return cores;  // bound: its own cores
  return std::max(1, machine / local);
}

void Communicator::barrier() const {
  if constexpr (kBuiltWithMpi)
    if (size_ > 1) ranks_barrier();
}

void Communicator::allreduce([[maybe_unused]] std::span<double> values, [[maybe_unused]] ReduceOp op) const {
  if constexpr (kBuiltWithMpi)
    if (size_ > 1) ranks_allreduce(values, op);
}

void Communicator::allreduce([[maybe_unused]] std::span<std::int64_t> values, [[maybe_unused]] ReduceOp op) const {
  if constexpr (kBuiltWithMpi)
    if (size_ > 1) ranks_allreduce(values, op);
}

double Communicator::sum(double v) const {
  allreduce(std::span<double>(&v, 1), ReduceOp::Sum);
  return v;
}
double Communicator::min(double v) const {
  allreduce(std::span<double>(&v, 1), ReduceOp::Min);
  return v;
}
double Communicator::max(double v) const {
  allreduce(std::span<double>(&v, 1), ReduceOp::Max);
  return v;
}
std::int64_t Communicator::sum(std::int64_t v) const {
  allreduce(std::span<std::int64_t>(&v, 1), ReduceOp::Sum);
  return v;
}
std::int64_t Communicator::max(std::int64_t v) const {
  allreduce(std::span<std::int64_t>(&v, 1), ReduceOp::Max);
  return v;
}

void Communicator::broadcast([[maybe_unused]] std::vector<std::byte>& bytes, [[maybe_unused]] int root) const {
  if constexpr (kBuiltWithMpi)
    if (size_ > 1) ranks_broadcast(bytes, root);
}

std::vector<std::vector<std::byte>> Communicator::gather(std::span<const std::byte> bytes,
                                                         [[maybe_unused]] int root) const {
  if constexpr (kBuiltWithMpi)
    if (size_ > 1) return ranks_gather(bytes, root);
  std::vector<std::vector<std::byte>> out;
  out.emplace_back(bytes.begin(), bytes.end());
  return out;
}

std::vector<std::vector<std::byte>> Communicator::alltoall(const std::vector<std::vector<std::byte>>& out) const {
  if (static_cast<int>(out.size()) != size_) fail("alltoall: {} buffers for {} ranks", out.size(), size_);
  if constexpr (kBuiltWithMpi)
    if (size_ > 1) return ranks_alltoall(out);
  return out;
}

std::vector<std::vector<std::byte>> Communicator::exchange(const std::vector<std::vector<std::byte>>& out,
                                                           [[maybe_unused]] int tag) const {
  if (static_cast<int>(out.size()) != size_) fail("exchange: {} buffers for {} ranks", out.size(), size_);
  if constexpr (kBuiltWithMpi)
    if (size_ > 1) return ranks_exchange(out, tag);
  return out;
}

void Communicator::send([[maybe_unused]] int to, [[maybe_unused]] int tag, [[maybe_unused]] std::span<const std::byte> bytes) const {
  if (size_ == 1) fail("send: a job of one rank has no one to send to");
  if constexpr (kBuiltWithMpi) ranks_send(to, tag, bytes);
}

std::vector<std::byte> Communicator::receive([[maybe_unused]] int from, [[maybe_unused]] int tag) const {
  if (size_ == 1) fail("receive: a job of one rank has no one to receive from");
  if constexpr (kBuiltWithMpi) return ranks_receive(from, tag);
  return {};
}

void Communicator::agree(const std::string& local_error) const {
  if (size_ == 1) {
    if (!local_error.empty()) throw RemoteError(0, local_error);
    return;
  }
  // The lowest failing rank, or size_ when none failed.
  std::int64_t origin = local_error.empty() ? size_ : rank_;
  allreduce(std::span<std::int64_t>(&origin, 1), ReduceOp::Min);
  if (origin == size_) return;
  const int from = static_cast<int>(origin);
  std::vector<std::byte> message;
  if (rank_ == from) {
    const auto* p = reinterpret_cast<const std::byte*>(local_error.data());
    message.assign(p, p + local_error.size());
  }
  broadcast(message, from);
  throw RemoteError(from, fmt::format("rank {}: {}", from,
                                      std::string(reinterpret_cast<const char*>(message.data()), message.size())));
}

}  // namespace strata::parallel
