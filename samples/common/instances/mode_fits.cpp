// samples/common/instances/ (see kernels.cpp): the fits and eigenproblems whose Eigen
// decompositions (SVD, complex eigensolvers) are slow to compile — the damped-mode fits of
// several channels (analysis/matrix_pencil.hpp, traveling_waves.hpp), the reduced-order wheel's
// eigenproblem and the p-k sweeps — in a unit of their own, so they build beside kernels.cpp.
#include <tdflutter/tdflutter.hpp>

namespace tdflutter::analysis {
template std::vector<damped_mode> matrix_pencil<double>(std::span<const std::span<const double>>, double, int, std::size_t);
template std::vector<damped_mode> complex_pencil<double>(std::span<const std::complex<double>>, double, int, std::size_t);
template std::vector<wave_mode> traveling_wave_modes<double>(const std::vector<std::vector<double>>&, std::size_t, double, int);
template std::vector<row_mode> coupled_modes<double>(const std::vector<std::vector<double>>&, std::size_t, double, int, std::size_t,
                                                     std::size_t);
template std::vector<row_mode> row_modes<double>(const std::vector<std::vector<double>>&, std::size_t, double, int, double, double,
                                                 double);
}  // namespace tdflutter::analysis
namespace tdflutter::analysis::detail {
template Eigen::ComplexEigenSolver<Eigen::MatrixXcd> first_order_eigen<1>(const Eigen::Matrix2cd&);
template Eigen::ComplexEigenSolver<Eigen::MatrixXcd> first_order_eigen<2>(const Eigen::Matrix4cd&);
template Eigen::Matrix<double, 1, 1> undamped_eigenvalues<1>(const Eigen::Matrix<double, 1, 1>&, const Eigen::Matrix<double, 1, 1>&);
template Eigen::Vector2d undamped_eigenvalues<2>(const Eigen::Matrix2d&, const Eigen::Matrix2d&);
}  // namespace tdflutter::analysis::detail
namespace tdflutter::cascade::detail {
template wheel_eigen solve_wheel(const wheel_structure&, const influence_coefficients&);
}  // namespace tdflutter::cascade::detail
namespace tdflutter::study {
template analysis::pk_sweep_result<2> pk_bending_torsion(const analysis_case&, const cascade::aerodynamic_table&,
                                                         const std::vector<double>&);
template analysis::pk_sweep_result<1> pk_pitch(const analysis_case&, const cascade::aerodynamic_table&, const std::vector<double>&);
}  // namespace tdflutter::study
