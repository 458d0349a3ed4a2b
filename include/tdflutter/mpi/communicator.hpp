#pragma once
/// \file communicator.hpp  The few MPI operations a distributed row needs, behind a small value
///                         type, and the process-wide MPI session. Optional: needs <mpi.h> and the
///                         tdflutter::mpi target (Debian: libopenmpi-dev).

// The C interface only: MPI's deprecated C++ bindings are not used (and warn under -Wextra).
#ifndef OMPI_SKIP_MPICXX
#define OMPI_SKIP_MPICXX 1
#endif
#ifndef MPICH_SKIP_MPICXX
#define MPICH_SKIP_MPICXX 1
#endif
#include <mpi.h>

#include <cstddef>
#include <exception>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

namespace tdflutter::mpi {

/// Starts MPI for the life of the object (if nothing else did) and finalizes it after. Threads
/// of a passage group never call MPI, so the main thread's calls are enough (FUNNELED). Left by
/// an exception, it does not finalize: the other processes may be waiting in a collective call
/// that MPI_Finalize would join and never leave; mpirun ends them when this process exits. (Alone, it finalizes.)
class session {
 public:
  session(int* argc, char*** argv) {
    int started = 0;
    MPI_Initialized(&started);
    if (started) return;
    int provided = 0;
    MPI_Init_thread(argc, argv, MPI_THREAD_FUNNELED, &provided);
    owner_ = true;
  }
  session(const session&) = delete;
  session& operator=(const session&) = delete;
  ~session() {
    int size = 1;
    if (!finalized()) MPI_Comm_size(MPI_COMM_WORLD, &size);
    if (std::uncaught_exceptions() == 0 || size == 1) finalize();
  }
  /// Finalizes now: for an error every process meets alike (bad input), so that they all leave
  /// through the same door and mpirun reports their exit status, not a lost process.
  void finalize() {
    if (owner_ && !finalized()) MPI_Finalize();
  }

 private:
  static bool finalized() {
    int finished = 0;
    MPI_Finalized(&finished);
    return finished != 0;
  }
  bool owner_ = false;
};

/// A communicator (not owned: MPI_COMM_WORLD by default) with the collectives of a distributed
/// passage group. Every call is collective over the communicator's processes unless it says not.
class communicator {
 public:
  explicit communicator(MPI_Comm comm = MPI_COMM_WORLD) : comm_(comm) {
    MPI_Comm_rank(comm_, &rank_);
    MPI_Comm_size(comm_, &size_);
  }

  [[nodiscard]] int rank() const { return rank_; }
  [[nodiscard]] int size() const { return size_; }
  [[nodiscard]] bool root() const { return rank_ == 0; }
  [[nodiscard]] MPI_Comm handle() const { return comm_; }

  [[nodiscard]] double max(double x) const {
    double y = 0.0;
    check(MPI_Allreduce(&x, &y, 1, MPI_DOUBLE, MPI_MAX, comm_), "MPI_Allreduce");
    return y;
  }
  /// The sum over processes, in rank order on every one (MPI_SUM may associate differently per
  /// process; gathering first keeps the value identical everywhere).
  [[nodiscard]] double sum(double x) const {
    std::vector<double> all(static_cast<std::size_t>(size_));
    check(MPI_Allgather(&x, 1, MPI_DOUBLE, all.data(), 1, MPI_DOUBLE, comm_), "MPI_Allgather");
    double s = 0.0;
    for (double v : all) s += v;
    return s;
  }
  [[nodiscard]] bool any(bool x) const {
    int in = x ? 1 : 0, out = 0;
    check(MPI_Allreduce(&in, &out, 1, MPI_INT, MPI_LOR, comm_), "MPI_Allreduce");
    return out != 0;
  }
  /// counts[r] values from offset displacements[r] of process r, in place, to every process.
  void all_gather(std::span<double> values, std::span<const int> counts, std::span<const int> displacements) const {
    check(MPI_Allgatherv(MPI_IN_PLACE, 0, MPI_DATATYPE_NULL, values.data(), counts.data(), displacements.data(), MPI_DOUBLE,
                         comm_),
          "MPI_Allgatherv");
  }
  void broadcast(std::span<double> values, int from = 0) const {
    check(MPI_Bcast(values.data(), static_cast<int>(values.size()), MPI_DOUBLE, from, comm_), "MPI_Bcast");
  }
  /// Sends `out` to process `to` while receiving `in` from process `from` (both sized alike).
  void send_receive(std::span<const double> out, int to, std::span<double> in, int from, int tag) const {
    check(MPI_Sendrecv(out.data(), static_cast<int>(out.size()), MPI_DOUBLE, to, tag, in.data(), static_cast<int>(in.size()),
                       MPI_DOUBLE, from, tag, comm_, MPI_STATUS_IGNORE),
          "MPI_Sendrecv");
  }
  void barrier() const { check(MPI_Barrier(comm_), "MPI_Barrier"); }

 private:
  static void check(int code, const char* what) {
    if (code == MPI_SUCCESS) return;
    char text[MPI_MAX_ERROR_STRING];
    int length = 0;
    MPI_Error_string(code, text, &length);
    throw std::runtime_error(std::string("mpi: ") + what + " failed: " + std::string(text, static_cast<std::size_t>(length)));
  }

  MPI_Comm comm_;
  int rank_ = 0, size_ = 1;
};

}  // namespace tdflutter::mpi
