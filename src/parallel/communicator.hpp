// Communicator: the thin MPI wrapper every parallel stage talks through.
//
// A process launched by mpiexec initialises MPI once (MpiSession) and its world communicator
// spans the job; a process started on its own runs as a job of one rank without touching MPI
// at all (MPI's singleton start costs 0.6 s, more than many whole commands), through the
// same calls: collectives return their input and a message to oneself is a copy. So the one
// code path serves 1 rank and P ranks.
//
// Faults. A stage that may fail on some ranks only (a missing piece, a field absent on one
// rank, an exception inside a filter) runs inside `collectively`: every rank catches its own
// error, then all ranks agree on whether anyone failed. If one did, every rank throws
// RemoteError carrying the lowest failing rank's message, so all of them exit non-zero with
// it instead of leaving the healthy ranks blocked in the next message (which is how pvbatch
// hangs). The stages between agreements are pure message passing whose sizes every rank knows.
//
// Builds without MPI (STRATA_MPI=OFF, which defines STRATA_WITHOUT_MPI for this layer and
// those after it): every communicator is a job of one rank, through the same one-rank paths
// below; the messages between ranks (communicator_mpi.cpp) are not compiled, nor is mpi.h
// included (communicator_serial.cpp stands in for the MPI entry points).
#pragma once
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <exception>
#include <new>
#include <span>
#include <string>
#include <type_traits>
#include <vector>

#ifndef STRATA_WITHOUT_MPI
#include <mpi.h>
#endif

#include "core/error.hpp"

namespace strata::parallel {

#ifndef STRATA_WITHOUT_MPI
inline constexpr bool kBuiltWithMpi = true;
using NativeComm = MPI_Comm;  ///< a solver's communicator, as MPI hands it out
#else
/// Without MPI there is no communicator to hold: this stands where MPI_Comm would
/// (SessionOptions::comm), and a Session given one refuses it.
inline constexpr bool kBuiltWithMpi = false;
enum class NativeComm : std::intptr_t {};
#endif
/// The communicator of a Fortran handle (MPI_Comm_c2f's), as the C and Fortran APIs pass it
/// (defined with MPI only: callers test kBuiltWithMpi first).
NativeComm native_comm_from_fortran(std::int64_t handle);

/// MPI for the whole process: initialised (with thread support "funneled") when the process
/// was launched by mpiexec, otherwise nothing. Finalised by the destructor. One per process.
class MpiSession {
 public:
  MpiSession(int* argc, char*** argv);
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;
  /// Whether MPI was initialised (launched by mpiexec). A build without MPI throws
  /// strata::Error instead when launched on several ranks: it cannot run on them.
  static bool active();
  /// Whether this process looks launched by mpiexec (Open MPI's or PMIx's environment).
  static bool launched_by_mpiexec();
  /// The job's size that mpiexec announces in the environment; 0 when none is announced.
  static int launched_ranks();
};

/// An error that happened on another rank (or on this one), agreed by all ranks.
class RemoteError : public Error {
 public:
  RemoteError(int origin, std::string message);
  int origin() const { return origin_; }  ///< the lowest rank that failed

 private:
  int origin_;
};

enum class ReduceOp { Sum, Min, Max };

class Communicator {
 public:
  /// The job's ranks (MPI_COMM_WORLD), or a job of one when MPI is not active.
  static Communicator world();
  /// A job of one rank, even under mpiexec (MPI_COMM_SELF), e.g. for serial reference runs.
  static Communicator self();
  /// A job of one rank that never calls MPI, whether or not it is initialised (a serial
  /// in-situ session of a solver that may not use MPI at all).
  static Communicator single();
  /// A duplicate of `comm` (a solver's communicator), so that strata's messages can never
  /// match the solver's; MPI must be initialised. The duplicate is strata's: release() it
  /// before MPI_Finalize.
  static Communicator duplicate(NativeComm comm);
  /// Frees the communicator made by duplicate() (and makes this a job of one rank); does
  /// nothing for the others, or when MPI is already finalised.
  void release();

  int rank() const { return rank_; }
  int size() const { return size_; }
  bool is_root() const { return rank_ == 0; }
  /// Null when MPI is not active.
  NativeComm handle() const { return comm_; }

  void barrier() const;

  /// In-place reductions over all ranks.
  void allreduce(std::span<double> values, ReduceOp op) const;
  void allreduce(std::span<std::int64_t> values, ReduceOp op) const;
  double sum(double v) const;
  double min(double v) const;
  double max(double v) const;
  std::int64_t sum(std::int64_t v) const;
  std::int64_t max(std::int64_t v) const;

  /// Root's bytes to every rank (resized on the others).
  void broadcast(std::vector<std::byte>& bytes, int root = 0) const;
  /// Every rank's bytes, on the root (empty elsewhere), in rank order.
  std::vector<std::vector<std::byte>> gather(std::span<const std::byte> bytes, int root = 0) const;
  /// out[r] goes to rank r; returns what each rank sent to this one, indexed by source.
  std::vector<std::vector<std::byte>> alltoall(const std::vector<std::vector<std::byte>>& out) const;

  /// The same as alltoall, as batched non-blocking messages: one MPI_Isend per non-empty
  /// buffer (after an exchange of sizes), so that ranks with nothing for each other send
  /// nothing. For sparse, large traffic (sort-middle's primitives).
  std::vector<std::vector<std::byte>> exchange(const std::vector<std::vector<std::byte>>& out, int tag = 11) const;

  /// Point to point, for the compositing and sort-middle stages (which post their own
  /// non-blocking messages through handle()). Tags below 1000 are the wrapper's own.
  void send(int to, int tag, std::span<const std::byte> bytes) const;
  std::vector<std::byte> receive(int from, int tag) const;

  /// How many ranks of this communicator run on this machine (MPI_COMM_TYPE_SHARED).
  int ranks_on_this_node() const;

  /// Fault agreement (see the file comment): `local_error` empty when this rank is fine.
  /// Returns normally when every rank is fine; otherwise throws RemoteError on every rank.
  void agree(const std::string& local_error) const;

 private:
  Communicator(NativeComm comm, int rank, int size, bool owned = false)
      : comm_(comm), rank_(rank), size_(size), owned_(owned) {}
  // The messages between ranks (size() > 1), communicator_mpi.cpp; the public calls above
  // take the one-rank path themselves and call these only in builds with MPI.
  void ranks_barrier() const;
  void ranks_allreduce(std::span<double> values, ReduceOp op) const;
  void ranks_allreduce(std::span<std::int64_t> values, ReduceOp op) const;
  void ranks_broadcast(std::vector<std::byte>& bytes, int root) const;
  std::vector<std::vector<std::byte>> ranks_gather(std::span<const std::byte> bytes, int root) const;
  std::vector<std::vector<std::byte>> ranks_alltoall(const std::vector<std::vector<std::byte>>& out) const;
  std::vector<std::vector<std::byte>> ranks_exchange(const std::vector<std::vector<std::byte>>& out, int tag) const;
  void ranks_send(int to, int tag, std::span<const std::byte> bytes) const;
  std::vector<std::byte> ranks_receive(int from, int tag) const;
  int ranks_on_this_node_mpi() const;

  NativeComm comm_;
  int rank_ = 0, size_ = 1;
  bool owned_ = false;  ///< made by duplicate()
};

/// Worker threads for each rank of `comm` by default: the cores the rank is bound to, or,
/// when it is not bound (it may run on every core), its share of the machine's cores among
/// the ranks on this machine. Collective when comm has more than one rank.
int default_thread_count(const Communicator& comm);

/// Runs `stage` on this rank and agrees on the outcome (see Communicator::agree): an
/// exception on any rank is rethrown on all of them as RemoteError. A stage that talks to
/// other ranks must call agree("") before each of its collective steps, so that a rank that
/// failed earlier in the stage meets the others there (and a RemoteError thrown by such an
/// agreement passes through here as it is, agreed already).
template <class Stage>
auto collectively(const Communicator& comm, Stage&& stage) -> decltype(stage()) {
  using Result = decltype(stage());
  std::string error;
  if constexpr (std::is_void_v<Result>) {
    try {
      stage();
    } catch (const RemoteError&) {
      throw;  // agreed already, inside the stage: every rank throws it
    } catch (const std::bad_alloc&) {
      error = "out of memory";
    } catch (const std::exception& e) {
      error = e.what();
      if (error.empty()) error = "unknown error";
    }
    comm.agree(error);
  } else {
    Result result{};
    try {
      result = stage();
    } catch (const RemoteError&) {
      throw;
    } catch (const std::bad_alloc&) {
      error = "out of memory";
    } catch (const std::exception& e) {
      error = e.what();
      if (error.empty()) error = "unknown error";
    }
    comm.agree(error);
    return result;
  }
}

/// Plain-data vectors as bytes and back, for messages.
template <class T>
std::span<const std::byte> as_bytes_of(const std::vector<T>& v) {
  return std::as_bytes(std::span<const T>(v));
}
template <class T>
std::vector<T> from_bytes(std::span<const std::byte> bytes) {
  std::vector<T> v(bytes.size() / sizeof(T));
  if (!v.empty()) std::memcpy(v.data(), bytes.data(), v.size() * sizeof(T));
  return v;
}

}  // namespace strata::parallel
