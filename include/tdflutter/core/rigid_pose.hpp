#pragma once
/// \file rigid_pose.hpp  What moves a blade and what the flow gives back: its rigid pose
///                       (pitch, plunge) and the section loads (lift, moment).
///
/// Conventions (docs/conventions.md): pitch α in radians from the mean position α₀, nose-up
/// positive, about the elastic axis; plunge h per semichord b (ξ = h/b), positive *down*, i.e.
/// along −n with n the unit normal of the mean chord turned +90° from the chord (for stagger θ,
/// n = (−sin θ, cos θ) in x axial, y tangential). Lift is the force along +n per ½ρ₁V₁²c, the
/// moment nose-up positive about the elastic axis per ½ρ₁V₁²c². So a downward plunge velocity
/// and a nose-up pitch both make positive lift (Theodorsen's signs).

namespace tdflutter {

struct rigid_pose {
  double pitch = 0.0;   ///< α − α₀ (rad)
  double plunge = 0.0;  ///< h/b, positive down
};

struct section_load {
  double lift = 0.0;    ///< c_l normal to the mean chord (along +n)
  double moment = 0.0;  ///< c_m about the elastic axis, nose-up
};

}  // namespace tdflutter
