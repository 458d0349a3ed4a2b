#pragma once
/// \file wheel.hpp  The whole-row response (study::wheel_response) with its passages spread over
///                  the processes of an MPI communicator: `mpirun -np P tdflutter wheel CASE.toml`.

// First: this header's unit in tests/compile then checks it alone as well.
#include "tdflutter/study/steady.hpp"

#include <memory>
#include <string>
#include <type_traits>

#include "tdflutter/mpi/communicator.hpp"
#include "tdflutter/mpi/ring.hpp"
#include "tdflutter/study/wheel.hpp"

namespace tdflutter::mpi {

/// What a distributed run shows its observer (model of `run_observer`): every event on the first
/// process only, the flow frames only when one process holds the whole row (a frame of part of a
/// row would be a wrong picture), a stop request when any process's observer asks (agreed every
/// step, so every process stops at the same step and writes its checkpoint), and one checkpoint
/// file per process: the observer's, with ".rank<r>of<P>" appended.
template <class Inner>
class collective_observer {
 public:
  collective_observer(Inner& inner, const communicator& comm) : inner_(inner), comm_(comm) {}

  [[nodiscard]] bool stop_requested() const { return comm_.any(inner_.stop_requested()); }

  template <class Event>
  void on(const Event& e) {
    if constexpr (std::is_same_v<Event, study::response_frame>) {
      if (comm_.size() == 1) notify(inner_, e);
    } else if (comm_.root()) {
      notify(inner_, e);
    }
  }

  [[nodiscard]] cascade::response_checkpointing response_checkpoint(double v_star) {
    auto ck = study::response_checkpoint(inner_, v_star);
    if (!ck.file.empty() && comm_.size() > 1)
      ck.file += ".rank" + std::to_string(comm_.rank()) + "of" + std::to_string(comm_.size());
    return ck;
  }

 private:
  Inner& inner_;
  const communicator& comm_;
};

/// The steady flow of the case, converged on the first process and broadcast (every process
/// builds the same passage grid; the flow field arrives bit for bit).
template <class Observer = null_observer>
study::steady_result steady_flow(const communicator& comm, const study::analysis_case& c, Observer&& observer = {}) {
  constexpr std::size_t per_node = conserved<2>::SizeAtCompileTime;
  if (comm.root()) {
    auto r = study::steady_flow(c, observer);
    comm.broadcast({reinterpret_cast<double*>(r.steady.state.data()), r.steady.state.size() * per_node});
    return r;
  }
  c.validate();
  cascade::cascade_flow flow(c.cascade, c.gas());
  const auto& g = flow.passage().grid;
  structured_field<conserved<2>> q(g.ni(), g.nj(), conserved<2>::Zero());
  comm.broadcast({reinterpret_cast<double*>(q.data()), q.size() * per_node});
  return {std::move(flow), {std::move(q), {}}, 0.0};
}

/// study::wheel_response with the row's passages spread over `comm`'s processes
/// (row_partition::split: contiguous, near-equal shares); every process returns the whole
/// result (all blades' histories and modes). A case with threads = 0 (all cores) runs one thread
/// per process when there are several processes, which then share the cores. `traffic`, when
/// given, counts what this process's ring sent.
template <class Model, class Observer = null_observer>
study::wheel_response_result wheel_response(const communicator& comm, const study::analysis_case& c, const study::wheel_settings& w,
                                            const study::steady_result& steady, double v_star, Observer& observer,
                                            std::shared_ptr<ring_traffic> traffic = nullptr) {
  w.validate(c.cascade.blades);
  auto local = c;
  if (local.threads == 0 && comm.size() > 1) local.threads = 1;
  collective_observer<Observer> o(observer, comm);
  return study::wheel_response<distributed<Model>>(local, w, steady, v_star, o, ring(comm, w.blades, std::move(traffic)));
}

}  // namespace tdflutter::mpi
