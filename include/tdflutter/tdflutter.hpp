#pragma once
/// \file tdflutter.hpp  Umbrella header: the whole core library (Eigen is its only dependency).

#include "tdflutter/version.hpp"

#include "tdflutter/core/concepts.hpp"
#include "tdflutter/core/error.hpp"
#include "tdflutter/core/ideal_gas.hpp"
#include "tdflutter/core/state.hpp"
#include "tdflutter/core/structured_field.hpp"

#include "tdflutter/flux/bc/bc_set.hpp"
#include "tdflutter/flux/bc/patch.hpp"
#include "tdflutter/flux/bc/periodic.hpp"
#include "tdflutter/flux/bc/prescribed_state.hpp"
#include "tdflutter/flux/bc/slip_wall.hpp"
#include "tdflutter/flux/bc/supersonic_inflow.hpp"
#include "tdflutter/flux/bc/supersonic_outflow.hpp"
#include "tdflutter/flux/bc/wake_cut.hpp"
#include "tdflutter/flux/dissipation.hpp"
#include "tdflutter/flux/euler.hpp"
#include "tdflutter/flux/face.hpp"

#include "tdflutter/grid/airfoil.hpp"
#include "tdflutter/grid/algebraic.hpp"
#include "tdflutter/grid/c_grid.hpp"
#include "tdflutter/grid/c_grid_layout.hpp"
#include "tdflutter/grid/elliptic_smoothing.hpp"
#include "tdflutter/grid/curvilinear_grid.hpp"
#include "tdflutter/grid/quality.hpp"

#include "tdflutter/io/atomic_file.hpp"
#include "tdflutter/io/grid_files.hpp"

#include "tdflutter/motion/prescribed.hpp"
#include "tdflutter/motion/stationary.hpp"
#include "tdflutter/motion/weighted_deformation.hpp"

#include "tdflutter/adi/beam_warming.hpp"
#include "tdflutter/adi/block_thomas.hpp"
#include "tdflutter/adi/block_tridiagonal.hpp"
#include "tdflutter/adi/diagonal_pentadiagonal.hpp"
#include "tdflutter/adi/euler_solver.hpp"
#include "tdflutter/adi/numerics.hpp"
#include "tdflutter/adi/pentadiagonal.hpp"
#include "tdflutter/adi/steady_convergence.hpp"
#include "tdflutter/adi/time_scheme.hpp"

#include "tdflutter/analysis/fourier.hpp"
#include "tdflutter/analysis/gas_dynamics.hpp"

#include "tdflutter/cascade/blade_loads.hpp"
#include "tdflutter/cascade/forced_pitching.hpp"
#include "tdflutter/cascade/interblade_phase.hpp"
#include "tdflutter/cascade/paper_cases.hpp"
#include "tdflutter/cascade/passage_motion.hpp"
#include "tdflutter/cascade/passage_grid.hpp"
#include "tdflutter/cascade/passage_group.hpp"

#include "tdflutter/structure/newmark.hpp"
#include "tdflutter/structure/typical_section.hpp"
