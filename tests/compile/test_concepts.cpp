// Every policy of the library models its concept; wrong types do not (the compile-fail cases in
// fail/ check the message a wrong type gets).
#include <cstdio>
#include <tdflutter/tdflutter.hpp>

using namespace tdflutter;

static_assert(gas_model<ideal_gas>);
static_assert(!gas_model<double>);
static_assert(flux_policy<flux::euler<2>>);
static_assert(flux_policy<flux::euler<3>>);
static_assert(!flux_policy<double>);
static_assert(sweep_policy<adi::block_tridiagonal, flux::euler<2>>);
static_assert(sweep_policy<adi::diagonal_pentadiagonal, flux::euler<2>>);
static_assert(sweep_policy<adi::block_tridiagonal, flux::euler<3>>);
static_assert(mesh_motion<motion::stationary>);
static_assert(mesh_motion<cascade::passage_motion>);
static_assert(!mesh_motion<int>);
static_assert(time_scheme<adi::euler_implicit> && adi::euler_implicit::order == 1);
static_assert(time_scheme<adi::bdf2> && adi::bdf2::order == 2);
static_assert(structural_model<structure::pitch_section>);
static_assert(structural_model<structure::pitch_plunge_section>);
static_assert(!structural_model<double>);
static_assert(structural_integrator<structure::newmark<>, 1>);
static_assert(structural_integrator<structure::newmark<>, 2>);
static_assert(boundary_condition<bc::slip_wall, flux::euler<2>>);
static_assert(boundary_condition<bc::supersonic_outflow, flux::euler<2>>);
static_assert(boundary_condition<bc::supersonic_inflow<conserved<2>>, flux::euler<2>>);
static_assert(boundary_condition<bc::periodic, flux::euler<2>>);
static_assert(boundary_condition<cascade::supersonic_passage::set_type<conserved<2>>, flux::euler<2>>);
static_assert(dissipation_policy<flux::scalar_dissipation, flux::euler<2>>);
static_assert(dissipation_policy<flux::matrix_dissipation, flux::euler<2>>);
static_assert(dissipation_policy<flux::limited_dissipation, flux::euler<3>>);
static_assert(passage_conditions<cascade::supersonic_passage>);
static_assert(interface_exchange<cascade::matched_ring, cascade::passage_group<>::solver_type>);
static_assert(!interface_exchange<double, cascade::passage_group<>::solver_type>);
static_assert(run_observer<null_observer>);
static_assert(run_observer<study::observer_base>);
static_assert(!run_observer<int>);
static_assert(flux::euler<3>::nvars == 5 && flux::euler<2>::nvars == 4);

int main() {
  std::puts("all concept checks hold (static_assert)");
  return 0;
}
