#pragma once
/// \file ring.hpp  The paper's multipassage exchange with the passages of a row spread over MPI
///                 processes: a policy of the passage group (cascade::flow_model's Exchange).

// First: this header's unit in tests/compile then checks it alone as well.
#include "tdflutter/cascade/flow_model.hpp"

#include <memory>
#include <span>
#include <type_traits>
#include <vector>

#include "tdflutter/cascade/row_partition.hpp"
#include "tdflutter/grid/c_grid_layout.hpp"
#include "tdflutter/mpi/communicator.hpp"

namespace tdflutter::mpi {

/// cascade::matched_ring across processes (model of `interface_exchange` and
/// `distributed_exchange`): process r owns the contiguous passages of row_partition::split, its
/// group holds only those, and each exchange sends its first passage's lines nj−2, nj−3 to the
/// process below and its last passage's to the one above (periodic over the processes, so the
/// row closes as the one-process ring does), then fills every ghost line node for node exactly as
/// matched_ring does. Values are copied, never combined, and the group agrees on every decision
/// (sub-iteration stop, divergence, stop request) through global_max/any, so each process's
/// histories are bit for bit those of the whole row on one process, for any process count.
/// What one process's ring sent (counted when asked for: ring's `traffic`).
struct ring_traffic {
  long exchanges = 0;       ///< ghost-line exchanges (one per sub-iteration, one per steady iteration)
  long bytes_sent = 0;      ///< to both neighbours together
  long reductions = 0;      ///< global_max, global_sum, any, all_gather calls
};

class ring {
 public:
  ring(communicator comm, int passages, std::shared_ptr<ring_traffic> traffic = nullptr)
      : comm_(comm), part_(cascade::row_partition::split(passages, comm.size(), comm.rank())), traffic_(std::move(traffic)) {
    for (int r = 0; r < comm_.size(); ++r) counts_.push_back(cascade::row_partition::split(passages, comm_.size(), r).count);
  }

  [[nodiscard]] const cascade::row_partition& partition() const { return part_; }
  [[nodiscard]] const communicator& comm() const { return comm_; }

  template <class Solver>
  void exchange(std::span<Solver> passages, const grid::c_grid_layout& l) const {
    using field = std::remove_cvref_t<decltype(passages.front().state())>;
    using value = std::remove_cvref_t<decltype(passages.front().state()(0, 0))>;  // an Eigen vector of doubles
    constexpr int per_node = value::SizeAtCompileTime;
    static_assert(per_node > 0, "mpi::ring: the state must be a fixed-size vector");
    const int n = static_cast<int>(passages.size()), ni = l.ni, nj = l.nj, size = comm_.size(), rank = comm_.rank();
    const auto at = [ni](int g, int i, int c) { return (static_cast<std::size_t>(g) * ni + i) * per_node + c; };
    const auto pack = [&](const field& q, std::vector<double>& b) {
      b.resize(2 * static_cast<std::size_t>(ni) * per_node);
      for (int g = 0; g < 2; ++g)
        for (int i = 0; i < ni; ++i)
          for (int c = 0; c < per_node; ++c) b[at(g, i, c)] = q(i, nj - 2 - g)[c];
    };
    pack(passages[static_cast<std::size_t>(n - 1)].state(), send_up_);
    pack(passages.front().state(), send_down_);
    received_below_.resize(send_up_.size()), received_above_.resize(send_down_.size());
    const int up = (rank + 1) % size, down = (rank + size - 1) % size;
    comm_.send_receive(send_up_, up, received_below_, down, 1);    // last passage → the process above
    comm_.send_receive(send_down_, down, received_above_, up, 2);  // first passage → the process below
    if (traffic_) ++traffic_->exchanges, traffic_->bytes_sent += static_cast<long>((send_up_.size() + send_down_.size()) * sizeof(double));
    // The neighbour's interior line nj−2−g at node m: a local passage, or the received lines.
    const auto neighbour = [&](int k, bool lower, int m, int g, value& out) {
      const int other = lower ? k - 1 : k + 1;
      if (other >= 0 && other < n) {
        out = passages[static_cast<std::size_t>(other)].state()(m, nj - 2 - g);
      } else {
        const auto& b = lower ? received_below_ : received_above_;
        for (int c = 0; c < per_node; ++c) out[c] = b[at(g, m, c)];
      }
    };
    for (int k = 0; k < n; ++k) {
      auto& q = passages[static_cast<std::size_t>(k)].state();
      for (int i = 0; i < ni; ++i) {
        if (i >= l.fan_first && i <= l.fan_last) continue;
        const int m = l.mirror(i);
        for (int g = 0; g < 2; ++g) neighbour(k, i < l.fan_first, m, g, q(i, nj + g));
      }
    }
  }

  [[nodiscard]] double global_max(double x) const {
    counted();
    return comm_.max(x);
  }
  [[nodiscard]] double global_sum(double x) const {
    counted();
    return comm_.sum(x);
  }
  [[nodiscard]] bool any(bool x) const {
    counted();
    return comm_.any(x);
  }
  /// Every process's block of `per_passage` values per owned passage, in place, to every process.
  void all_gather(std::span<double> all, int per_passage) const {
    counted();
    if (per_passage != gathered_per_passage_) {  // once: the loads are gathered every step
      gather_counts_.clear(), gather_offsets_.clear();
      for (int c : counts_) {
        gather_offsets_.push_back(gather_counts_.empty() ? 0 : gather_offsets_.back() + gather_counts_.back());
        gather_counts_.push_back(c * per_passage);
      }
      gathered_per_passage_ = per_passage;
    }
    comm_.all_gather(all, gather_counts_, gather_offsets_);
  }

  template <class Writer>
  void save(Writer&) const {}
  template <class Reader>
  void load(Reader&) {}

 private:
  void counted() const {
    if (traffic_) ++traffic_->reductions;
  }

  communicator comm_;
  cascade::row_partition part_;
  std::shared_ptr<ring_traffic> traffic_;  // shared by the copies the group and its builders make
  std::vector<int> counts_;
  mutable std::vector<double> send_up_, send_down_, received_below_, received_above_;
  mutable std::vector<int> gather_counts_, gather_offsets_;
  mutable int gathered_per_passage_ = 0;
};

/// A flow model with its passages spread over processes: Model's flux, scheme and conditions,
/// the exchange mpi::ring.
template <class Model>
using distributed = cascade::flow_model<typename Model::flux_type, typename Model::scheme_type, typename Model::conditions_type, ring>;

}  // namespace tdflutter::mpi
