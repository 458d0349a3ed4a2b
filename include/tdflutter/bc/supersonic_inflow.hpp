#pragma once
/// \file supersonic_inflow.hpp  Supersonic inlet: density, both velocity components and pressure
///                              specified and uniform (paper, "Boundary conditions").

#include <cmath>
#include <sstream>

#include "tdflutter/bc/prescribed_state.hpp"

namespace tdflutter::bc {

/// Uniform inflow state on the patch nodes (model of `boundary_condition`). All four
/// characteristics enter a supersonic inlet, so specifying everything is well posed;
/// `validate` checks that the Mach number normal to the boundary exceeds one and enters.
template <class State>
class supersonic_inflow : public prescribed_state<State> {
 public:
  supersonic_inflow(State inflow, std::vector<patch> patches)
      : prescribed_state<State>(inflow, std::move(patches)), inflow_(inflow) {}

  template <class Flux>
  void validate(const grid::curvilinear_grid& g, const Flux& flux) const {
    prescribed_state<State>::validate(g, flux);
    for (const auto& p : this->patches())
      for_each_node(p, g.ni(), g.nj(), [&](const patch_node& n) {
        const bool along_i = p.where == side::i_min || p.where == side::i_max;
        const auto f = along_i ? g.xi_face(n.i, n.j) : g.eta_face(n.i, n.j);
        // Inward normal: ξ (or η) increases into the domain on the min sides.
        const double sign = (p.where == side::i_min || p.where == side::j_min) ? 1.0 : -1.0;
        const double mach_n = sign * flux.contravariant_velocity(inflow_, f) /
                              (flux.sound_speed(inflow_) * f.normal.norm());
        if (!(mach_n > 1.0)) {
          std::ostringstream m;
          m << "supersonic_inflow: the Mach number normal to side " << to_string(p.where) << " is " << mach_n
            << " at node (" << n.i << ", " << n.j << "); a supersonic inlet needs it > 1 (flow entering)";
          throw invalid_input(m.str());
        }
      });
  }

 private:
  State inflow_;
};

}  // namespace tdflutter::bc
