find_package(GTest REQUIRED)
# Every unit here at the programs' level (TDFLUTTER_PROGRAM_OPTIONS, top-level CMakeLists.txt).
add_compile_options(${TDFLUTTER_PROGRAM_OPTIONS})
include(GoogleTest)

# One executable per module keeps the build short on two cores; each test is a ctest test. The
# cascade solvers and study stages come precompiled from tdflutter_instances, and the library's
# and GoogleTest's headers from one precompiled header that every test shares (parsing them,
# and the templates their inline functions use, was half of each test file's compile time).
add_library(tdflutter_test_pch OBJECT pch.cpp)
target_link_libraries(tdflutter_test_pch PUBLIC tdflutter_instances GTest::gtest)
target_precompile_headers(tdflutter_test_pch PUBLIC <tdflutter/tdflutter.hpp> <gtest/gtest.h>)
function(tdflutter_test name)
  add_executable(${name} ${ARGN})
  # A module's test files compile as one unit: they share the templates they instantiate.
  set_target_properties(${name} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 0)
  target_link_libraries(${name} PRIVATE tdflutter_instances GTest::gtest GTest::gtest_main)
  target_precompile_headers(${name} REUSE_FROM tdflutter_test_pch)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

tdflutter_test(test_flux flux/test_euler.cpp flux/test_dissipation.cpp flux/test_boundary_conditions.cpp)
tdflutter_test(test_grid grid/test_metrics.cpp grid/test_airfoil.cpp grid/test_c_grid.cpp grid/test_elliptic_smoothing.cpp
               grid/test_weighted_deformation.cpp grid/test_section_file.cpp)
target_compile_definitions(test_grid PRIVATE TDFLUTTER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
tdflutter_test(test_cascade cascade/test_interblade_phase.cpp cascade/test_steady_cascade.cpp
               cascade/test_loads_and_harmonics.cpp cascade/test_forced_pitching.cpp)
tdflutter_test(test_aeroelastic cascade/test_aeroelastic.cpp cascade/test_restart.cpp)
tdflutter_test(test_adi adi/test_line_solvers.cpp adi/test_freestream.cpp core/test_thread_team.cpp)
tdflutter_test(test_structure structure/test_newmark.cpp structure/test_response.cpp structure/test_pk_flutter.cpp
               structure/test_wheel_modes.cpp)
tdflutter_test(test_theory theory/test_supersonic_cascade.cpp)
tdflutter_test(test_study study/test_error_estimate.cpp study/test_theory_ahead.cpp study/test_influence.cpp study/test_bending_torsion.cpp
               study/test_wheel.cpp)
tdflutter_test(test_allocation adi/test_no_allocation.cpp)
tdflutter_test(test_verification verification/test_gas_dynamics.cpp verification/test_corner_flows.cpp verification/test_moving_wall.cpp
               verification/test_order_of_accuracy.cpp)

if(TDFLUTTER_HAS_RENDER)
  tdflutter_test(test_render render/test_render.cpp)
  target_link_libraries(test_render PRIVATE tdflutter::render)
endif()

add_subdirectory(compile)

# The whole row across processes: one test program on 1, 2 and 3 MPI processes (3 on two cores:
# oversubscribed), each run compared bit for bit with the one-process wheel. OpenMPI's mpirun
# refuses to run as root unless told (CI runs as root): the two variables below tell it.
set(mpi_environment "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
function(tdflutter_mpi_test name ranks)
  add_test(NAME ${name} COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} ${ranks} --oversubscribe ${MPIEXEC_PREFLAGS} ${ARGN})
  set(cores ${ranks})
  if(cores GREATER 2)
    set(cores 2)
  endif()
  set_tests_properties(${name} PROPERTIES ENVIRONMENT "${mpi_environment}" PROCESSORS ${cores} TIMEOUT 300)
endfunction()
if(TARGET tdflutter::mpi)
  add_executable(test_mpi mpi/test_distributed_wheel.cpp)
  target_link_libraries(test_mpi PRIVATE tdflutter_instances tdflutter::mpi GTest::gtest)
  foreach(ranks 1 2 3)
    tdflutter_mpi_test(mpi.distributed_wheel.ranks_${ranks} ${ranks} $<TARGET_FILE:test_mpi>)
  endforeach()
endif()

if(NOT TARGET tdflutter::case_file)
  return()
endif()
tdflutter_test(test_case_file case_file/test_case_file.cpp case_file/test_exit_status.cpp)
target_link_libraries(test_case_file PRIVATE tdflutter::case_file)
target_include_directories(test_case_file PRIVATE ${PROJECT_SOURCE_DIR}/samples)  # common/exit_status.hpp
target_compile_definitions(test_case_file PRIVATE TDFLUTTER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# The fuzz target's inputs (seed corpus and every crash found) replayed with the normal compiler.
add_executable(fuzz_case_file_replay fuzz/replay.cpp fuzz/fuzz_case_file.cpp)
target_link_libraries(fuzz_case_file_replay PRIVATE tdflutter::case_file tdflutter_build_flags)
add_test(NAME reliability.fuzz_corpus_replay
         COMMAND fuzz_case_file_replay ${PROJECT_SOURCE_DIR}/cases ${CMAKE_CURRENT_SOURCE_DIR}/cases
                 ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/regressions)

# The coordinate-file reader's fuzz target, replayed on every section file of the project.
add_executable(fuzz_section_file_replay fuzz/replay.cpp fuzz/fuzz_section_file.cpp)
target_link_libraries(fuzz_section_file_replay PRIVATE tdflutter tdflutter_build_flags)
add_test(NAME reliability.fuzz_section_corpus_replay
         COMMAND fuzz_section_file_replay ${PROJECT_SOURCE_DIR}/cases/sections ${CMAKE_CURRENT_SOURCE_DIR}/sections)

set(cases ${CMAKE_CURRENT_SOURCE_DIR}/cases)
# A program on a bad case file: exit status 2 and a message matching `expect`.
function(expect_exit_2 test program case expect)
  add_test(NAME ${test} COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:${program}> "-DCASE=${case}" "-DEXPECT=${expect}"
                                -P ${cases}/expect_exit_2.cmake)
endfunction()

# The steady_cascade sample: a reduced case runs and writes its files; bad case files are
# refused with the file, line and key named (exit status 2).
add_test(NAME samples.steady_cascade.runs COMMAND steady_cascade ${cases}/small.toml --output ${CMAKE_CURRENT_BINARY_DIR}/steady_small)
set_tests_properties(samples.steady_cascade.runs PROPERTIES PASS_REGULAR_EXPRESSION "converged 8.[0-9]+ orders.*wrote")
expect_exit_2(samples.steady_cascade.rejects_unknown_key steady_cascade ${cases}/unknown_key.toml "unknown_key.toml:3: unknown key 'flow.mahc'")
expect_exit_2(samples.steady_cascade.rejects_wrong_type steady_cascade ${cases}/wrong_type.toml "wrong_type.toml:3: key 'grid.ni' has the wrong type")
expect_exit_2(samples.steady_cascade.rejects_subsonic steady_cascade ${cases}/subsonic.toml "subsonic.toml: flow.mach = 0.9[0-9]* must be > 1")
expect_exit_2(samples.steady_cascade.rejects_bad_gap steady_cascade ${cases}/bad_gap.toml "bad_gap.toml: c_grid: gap g/c = -0.3[0-9]* must be > 0")

# σ = 180° on a reduced grid: periodic within the cycle cap, Im{c_m} > 0 (the paper's fig. 6
# has the flat plate unstable at σ = 180°, k_b = 1), and the same coefficient for both blades.
add_test(NAME samples.forced_pitching.runs
         COMMAND forced_pitching ${cases}/small_flat_plate.toml --sigma 180 --kb 1.0 --steps-per-cycle 100 --max-cycles 6
                 --output ${CMAKE_CURRENT_BINARY_DIR}/forced_small)
set_tests_properties(samples.forced_pitching.runs PROPERTIES
                     PASS_REGULAR_EXPRESSION "periodic after [0-9]+ cycles.*blade 0: Re\\{c_m\\} = [-+0-9.]+, Im\\{c_m\\} = \\+[0-9.]+ per radian  \\(unstable\\)")
expect_exit_2(samples.forced_pitching.rejects_a_phase_that_does_not_close forced_pitching
              "${cases}/small_flat_plate.toml;--sigma;7.3;--kb;1" "sigma = 7.3 deg does not close within N = 44")

# The frequency domain by influence coefficients (the default): the window from the Mach-wave
# geometry, the critical σ, the crossing and the row's boundary.
add_test(NAME samples.frequency_domain.runs
         COMMAND frequency_domain ${cases}/small_flat_plate.toml --output ${CMAKE_CURRENT_BINARY_DIR}/frequency_domain_small)
set(expect "influence window: 5 passages \\(2 below, 2 above.*by influence coefficients.*critical sigma = 18[0-9.]+ deg")
string(APPEND expect ".*sigma = 180.00 deg: Im\\{c_m\\} = 0 at k_b = 1\\.[0-9]+ \\(C_k interpolated.*the row's boundary: k_b,F = 1\\.[0-9]+")
string(APPEND expect ".*influence_coefficients.csv.*stability_boundary.csv")
set_tests_properties(samples.frequency_domain.runs PROPERTIES PASS_REGULAR_EXPRESSION "${expect}")
# The paper's way, a reduced sweep of groups (σ = 0, 90, 180, 270 at k_b = 1 and 1.5): the
# crossing is bracketed at the critical σ and found by regula falsi.
add_test(NAME samples.frequency_domain.groups
         COMMAND frequency_domain ${cases}/small_flat_plate.toml --method groups --sigma-step 90
                 --output ${CMAKE_CURRENT_BINARY_DIR}/frequency_domain_groups)
set_tests_properties(samples.frequency_domain.groups PROPERTIES
                     PASS_REGULAR_EXPRESSION "critical sigma = 180.0 deg.*sigma = 180.0 deg: Im\\{c_m\\} = 0 at k_b = 1\\.[0-9]+ \\(linear")
# The distance to the linear theory over σ, on two small grids and thicknesses (the study of
# README "Over σ against the theory" runs 199 × 22 to 793 × 85): every row of its table, the
# Richardson and the zero-thickness rows included, must be printed with numbers.
add_test(NAME samples.convergence_to_theory.runs
         COMMAND convergence_to_theory ${cases}/small_flat_plate.toml --grids 51x8,101x14 --thickness 0.01,0.005
                 --output ${CMAKE_CURRENT_BINARY_DIR}/convergence_to_theory)
set(expect "crossing k_b = 1\\.15453 at sigma = 180.*\\| 1\\.00 % \\| 51x8 \\| 1\\.[0-9]+ \\([-+][0-9.]+ %\\) \\|")
string(APPEND expect ".*\\| -> 0 \\| Richardson, order 2 \\| 1\\.[0-9]+ \\([-+][0-9.]+ %\\) \\| +[0-9.]+ % \\( *[0-9]+ deg\\) \\|")
set_tests_properties(samples.convergence_to_theory.runs PROPERTIES PASS_REGULAR_EXPRESSION "${expect}")

if(NOT TARGET tdflutter_cli)
  return()
endif()
# A consumer project built against the *installed* package (find_package(tdflutter CONFIG)): a
# ~30-line flat-plate analysis gives the command line's summary.json.
# The consumer compiles through ccache when the main build does (run.cmake sets its settings).
set(ccache "")
if(CMAKE_CXX_COMPILER_LAUNCHER AND TDFLUTTER_CCACHE_PROGRAM)
  set(ccache ${TDFLUTTER_CCACHE_PROGRAM})
endif()
add_test(NAME downstream_find_package
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/downstream
                 -DGENERATOR=${CMAKE_GENERATOR} -DCLI=$<TARGET_FILE:tdflutter_cli> -DMARCH=${TDFLUTTER_MARCH}
                 -DCCACHE=${ccache}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/downstream/run.cmake)
# COST: the longest tests start first, so a clean clone (no timing history) does not end on them.
set_tests_properties(downstream_find_package PROPERTIES TIMEOUT 400 COST 90)

# The whole analysis on a reduced grid and time step: the two V* bracket zero damping, the
# search ends, and the plots, animation and ParaView series are written.
set(small_flutter ${cases}/small_flat_plate.toml --set unsteady.steps_per_cycle=60 --set unsteady.free_cycles=5
                  --set frequency_domain.sigma_step_deg=90)
# A section from a coordinate file: `tdflutter grid` builds its grid and writes the section back
# (tests/grid checks the reader itself); every kind of bad file exits 2 naming its line.
set(sections ${CMAKE_CURRENT_SOURCE_DIR}/sections)
add_test(NAME cli.grid.reads_a_coordinate_file COMMAND tdflutter_cli grid ${cases}/small_coordinates.toml
                                                       --output ${CMAKE_CURRENT_BINARY_DIR}/grid_coordinates)
set_tests_properties(cli.grid.reads_a_coordinate_file PROPERTIES
                     PASS_REGULAR_EXPRESSION "all > 0.*t/c = 0.04[0-9]+, leading edge sharp, trailing edge sharp.*section.dat")
foreach(bad "empty.dat:2: no points" "too_few.dat:6: too few points" "text_in_number.dat:22: '0.0abc' is not a number"
            "nan.dat:22: 'nan' is not a finite number" "three_columns.dat:22: expected two numbers" "doubled.dat:23: doubled point"
            "out_of_order.dat:12: x goes back" "self_intersecting.dat:25: the contour crosses itself" "not_closed.dat:61: not closed"
            "lednicer_counts.dat:2: Lednicer counts" "no_area.dat:42: the points enclose no area"
            "text_after_points.dat:32: text where a point")
  string(REGEX REPLACE "\\.dat:.*" "" kind "${bad}")
  string(REGEX MATCH "^[^:]*:(.*)$" whole "${bad}")  # (REGEX REPLACE would strip "^[^:]*:" again and again)
  set(expect "${CMAKE_MATCH_1}")
  expect_exit_2(cli.grid.rejects_section_${kind} tdflutter_cli
                "grid;${cases}/small_coordinates.toml;--set;geometry.file=${sections}/bad/${kind}.dat;--output;${CMAKE_CURRENT_BINARY_DIR}/grid_bad"
                "bad/${kind}.dat:${expect}")
endforeach()

# A sharp biconvex row against shock–expansion theory (M 2.61, t/c 0.03, α₀ 0; README, "Any
# blade section"): on 399 × 43 the surface pressure is within 1 % of the theory from s = 0.05
# to 0.1 chord before the neighbour's wave (measured 0.51 %; 0.88 % on 199 × 22).
add_test(NAME samples.sharp_sections.within_one_percent_of_shock_expansion
         COMMAND sharp_sections --quick --ni 399 --nj 43 --output ${CMAKE_CURRENT_BINARY_DIR}/sharp_sections)
set_tests_properties(samples.sharp_sections.within_one_percent_of_shock_expansion PROPERTIES
                     PASS_REGULAR_EXPRESSION "2\\.61   0\\.03    0\\.0   \\| [^|]+\\| 0\\.00[0-9]+ \\(")
# The nose shocks' own lines (the row's last column) within 0.3° of θ–β–M on 797 × 85 (the
# first case, ≈ 13 s): lower 2.929° (2.629–3.229; measured 3.100), upper 53.071° (52.771–53.371;
# measured 52.987). The lines forced through the nose (3.614 and 52.487) would fail.
add_test(NAME samples.sharp_sections.nose_shocks_within_0.3_deg_of_theta_beta_M
         COMMAND sharp_sections --quick --ni 797 --nj 85 --output ${CMAKE_CURRENT_BINARY_DIR}/sharp_sections_fine)
set(expect "2\\.61   0\\.03    0\\.0   \\|[^\n]*\\| +(2\\.(6[3-9]|[7-9][0-9])|3\\.([01][0-9]|2[0-2]))[0-9]* / +(52\\.(7[7-9]|[89][0-9])|53\\.([0-2][0-9]|3[0-6]))[0-9]*\n")
set_tests_properties(samples.sharp_sections.nose_shocks_within_0.3_deg_of_theta_beta_M PROPERTIES PASS_REGULAR_EXPRESSION "${expect}" COST 15)

add_test(NAME cli.flutter.runs COMMAND tdflutter_cli flutter ${small_flutter} --output ${CMAKE_CURRENT_BINARY_DIR}/flutter_small)
set(flutter_expect "paper's method \\(linear between V\\* = 0.600 and 1.000\\): V\\*_F = 0\\.[0-9]+.*automatic search")
string(APPEND flutter_expect ".*Error bars at sigma = 180 deg.*V\\*_F = 0\\.[0-9]+ \\+- 0\\.[0-9]+")
if(TDFLUTTER_HAS_RENDER)
  string(APPEND flutter_expect ".*animation: [0-9]+ frames")
endif()
set_tests_properties(cli.flutter.runs PROPERTIES PASS_REGULAR_EXPRESSION "${flutter_expect}" TIMEOUT 300 COST 8)
if(TDFLUTTER_HAS_RENDER)
  # The pictures are a module the CLI loads when it draws (render/plugin.hpp): the CLI itself must
  # not link OpenCV or OSMesa, whose ~250 libraries the loader would map on every start.
  add_test(NAME cli.links_no_picture_libraries COMMAND ldd $<TARGET_FILE:tdflutter_cli>)
  set_tests_properties(cli.links_no_picture_libraries PROPERTIES PASS_REGULAR_EXPRESSION "libtomlplusplus"
                       FAIL_REGULAR_EXPRESSION "libopencv|libOSMesa|libLLVM")
  # Without a module, or with one from another build, the CLI still computes and writes its files
  # and says why it drew nothing.
  add_library(stale_render_plugin MODULE cli/stale_render_plugin.cpp)
  set_target_properties(stale_render_plugin PROPERTIES CXX_VISIBILITY_PRESET hidden)
  set(steady_small steady ${cases}/small_flat_plate.toml --threads 1)
  add_test(NAME cli.steady.without_a_render_module COMMAND tdflutter_cli ${steady_small} --output ${CMAKE_CURRENT_BINARY_DIR}/no_module)
  set_tests_properties(cli.steady.without_a_render_module PROPERTIES
                       ENVIRONMENT "TDFLUTTER_RENDER_PLUGIN=${CMAKE_CURRENT_BINARY_DIR}/no_such_module.so"
                       PASS_REGULAR_EXPRESSION "plots and animation skipped: TDFLUTTER_RENDER_PLUGIN=[^ ]*no_such_module.so does not exist.*wrote")
  add_test(NAME cli.steady.refuses_a_render_module_from_another_build
           COMMAND tdflutter_cli ${steady_small} --output ${CMAKE_CURRENT_BINARY_DIR}/stale_module)
  set_tests_properties(cli.steady.refuses_a_render_module_from_another_build PROPERTIES
                       ENVIRONMENT "TDFLUTTER_RENDER_PLUGIN=$<TARGET_FILE:stale_render_plugin>"
                       PASS_REGULAR_EXPRESSION "skipped: [^ ]*stale_render_plugin.so comes from another build \\(its stamp v0/1/2/3/4/5/6, this program's v1/.*wrote")
endif()
foreach(bad IN ITEMS bad_sigma bad_coupling bad_speeds bad_time_scheme bad_method bad_window bad_unbalance bad_structure_model
                    bad_plunge_start bad_wall)
  set(case "flutter;${cases}/${bad}.toml")
  set(expect_bad_sigma "bad_sigma.toml: unsteady.sigma_deg: .*7.3")
  set(expect_bad_coupling "bad_coupling.toml:3: unsteady.coupling = 'implicit' \\(allowed: sequential, extrapolated\\)")
  set(expect_bad_speeds "bad_speeds.toml: flutter.reduced_speeds must be \\[V1, V2\\] with 0 < V1 < V2")
  set(expect_bad_time_scheme "bad_time_scheme.toml:3: frequency_domain.time_scheme = 'crank_nicolson' \\(allowed: bdf2, euler_implicit\\)")
  set(expect_bad_method "bad_method.toml:3: frequency_domain.method = 'lane' \\(allowed: influence, groups, both\\)")
  set(expect_bad_window "bad_window.toml: frequency_domain.window = \\[2, -1\\] must be \\[0, 0\\]")
  set(expect_bad_unbalance "bad_unbalance.toml:6: structure.static_unbalance = 0.45[0-9]* needs x_alpha\\^2 < r_alpha\\^2 = 0.18[0-9]*.*not a physical section")
  set(expect_bad_structure_model "bad_structure_model.toml:3: structure.model = 'bending' \\(allowed: pitch, pitch_plunge\\)")
  set(expect_bad_wall "bad_wall.toml:3: flow.wall = 'no_slip' \\(allowed: zeroth_order, linear, normal_momentum\\)")
  set(expect_bad_plunge_start "bad_plunge_start.toml: .*unsteady.plunge_amplitude need structure.model = .pitch_plunge.")
  expect_exit_2(cli.flutter.rejects_${bad} tdflutter_cli "${case}" "${expect_${bad}}")
endforeach()

# Bending–torsion on the reduced plate: the aerodynamic matrices, the p-k sweep (its stiff-plunge
# limit is the pitch section's V*_F), one time-domain search beside the p-k; a bad list refused.
add_test(NAME samples.bending_torsion.runs
         COMMAND bending_torsion ${cases}/small_bending_torsion.toml --kb 0.3,0.45,0.6,0.8,1.0,1.2,1.4,1.7,2.0,2.5 --ratios 0.5,1.2
                 --time-domain 0.5 --stiff-time-domain 0 --output ${CMAKE_CURRENT_BINARY_DIR}/bending_torsion_small)
set_tests_properties(samples.bending_torsion.runs PROPERTIES COST 4 PASS_REGULAR_EXPRESSION
                     "p-k, pitch only: V\\*_F = 0\\.[0-9]+.*omega_h/omega_alpha = 1.20.*[-+]0\\.00[0-9]+ % from pitch only.*time domain, omega_h/omega_alpha = 0.50: V\\*_F = 1\\.0[0-9]+ against the p-k 1\\.0[0-9]+.*wrote")
expect_exit_2(samples.bending_torsion.rejects_a_bad_list bending_torsion "${cases}/small_bending_torsion.toml;--ratios;0.5,x"
              "--ratios needs positive numbers separated by commas, got 'x'")
expect_exit_2(samples.bending_torsion.needs_a_plunging_section bending_torsion "${cases}/small_flat_plate.toml"
              "the case's structure.model must be .pitch_plunge.")

# The grid matrix's finest ξ (the flat plate's 797 x 22) pitching at 2 deg through a whole cycle.
# It folded at its trailing-edge tip (GCL volume -5e-9 at node (132, 1)) while the cells there
# stayed positive, until the time metrics took each face's mean velocity (curvilinear_grid::
# update_time_metrics). Two cycles are not yet periodic (exit 3, not judged here): the test asks
# that the run gets through them and prints c_m. A real fold names the keys: test_exit_status.
add_test(NAME cli.forced.flat_plate_797x22_pitches_2deg_without_folding
         COMMAND tdflutter_cli forced ${PROJECT_SOURCE_DIR}/cases/flat_plate.toml --sigma 0 --kb 1
                 --set unsteady.amplitude_deg=2 --set grid.ni=797 --set frequency_domain.max_cycles=2
                 --output ${CMAKE_CURRENT_BINARY_DIR}/forced_797x22)
set_tests_properties(cli.forced.flat_plate_797x22_pitches_2deg_without_folding PROPERTIES COST 3
                     PASS_REGULAR_EXPRESSION "c_m per radian about x'/c = 0.30: Re = [-+]0\\.[0-9]+, Im = [-+]0\\.[0-9]+")

# The cambered section from a coordinate file pitching at 2 deg: with the default
# grid.fan_free_fraction (0.3) its moving grid folded next to the drooped nose already at 1 deg
# (node (93, 7)); the case solves 45 % of the fan's layers (cases/cambered_rotor.toml).
add_test(NAME cli.forced.cambered_rotor_pitches_2deg_without_folding
         COMMAND tdflutter_cli forced ${PROJECT_SOURCE_DIR}/cases/cambered_rotor.toml --sigma 180 --kb 0.5
                 --set unsteady.amplitude_deg=2 --set frequency_domain.max_cycles=2)
set_tests_properties(cli.forced.cambered_rotor_pitches_2deg_without_folding PROPERTIES
                     PASS_REGULAR_EXPRESSION "c_m per radian about x'/c = 0.50: Re = [-+]0\\.[0-9]+, Im = [-+]0\\.[0-9]+")
expect_exit_2(cli.forced.rejects_a_fan_free_fraction_of_1 tdflutter_cli
              "forced;${PROJECT_SOURCE_DIR}/cases/cambered_rotor.toml;--sigma;180;--kb;0.5;--set;grid.fan_free_fraction=1.0"
              "grid.fan_free_fraction = 1.000000 must be in \\[0, 1\\)")

# The linear theory of the flat-plate case (its own numbers are checked in test_theory), and a
# case it does not describe refused with the reason and the key.
add_test(NAME cli.theory.runs COMMAND tdflutter_cli theory ${PROJECT_SOURCE_DIR}/cases/flat_plate.toml
                                      --output ${CMAKE_CURRENT_BINARY_DIR}/theory)
set_tests_properties(cli.theory.runs PROPERTIES PASS_REGULAR_EXPRESSION
                     "C_\\+1 = .*least stable sigma at k_b = 1: 18[0-9.]+ deg.*the row \\(worst over all sigma\\): k_b,F = 1\\.1[0-9]+.*theory.csv")
expect_exit_2(cli.theory.rejects_a_biconvex_section tdflutter_cli "theory;${PROJECT_SOURCE_DIR}/cases/sstf_rotor.toml"
              "theory: geometry.section is not 'flat_plate'")

# A response killed for real (SIGKILL) and one stopped by SIGTERM at a given step, each
# restarted from its checkpoint: the history must be byte-identical to an uninterrupted run's.
add_test(NAME reliability.kill_and_restart
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/restart/kill_and_restart.sh $<TARGET_FILE:tdflutter_cli>
                 ${PROJECT_SOURCE_DIR}/cases/flat_plate.toml ${CMAKE_CURRENT_BINARY_DIR}/kill_and_restart)
set_tests_properties(reliability.kill_and_restart PROPERTIES TIMEOUT 300 COST 20
                     PASS_REGULAR_EXPRESSION "SIGKILL: restarted run identical.*SIGTERM: restarted run identical.*sweep \\(influence\\) SIGTERM: restarted sweep identical.*sweep \\(groups\\) SIGTERM: restarted sweep identical")

# The whole row: a 4-blade wheel of the reduced plate with the reduced-order model beside it, a
# small alternate-mistuning study and the Monte Carlo; bad [wheel] tables exit 2 with the key.
add_test(NAME samples.wheel.runs
         COMMAND wheel ${cases}/small_wheel.toml --alternate 0.04 --monte-carlo 20 --scatter 0.02
                 --output ${CMAKE_CURRENT_BINARY_DIR}/wheel_small)
set_tests_properties(samples.wheel.runs PROPERTIES COST 3 PASS_REGULAR_EXPRESSION
                     "least stable model mode.*alternate mistuning 0.040: V\\*_F = .*Monte Carlo: 20 rows")
expect_exit_2(samples.wheel.rejects_a_list_of_the_wrong_length wheel ${cases}/bad_wheel_list.toml
              "bad_wheel_list.toml:6: wheel.mistuning_list has 3 entries, wheel.blades = 4")
expect_exit_2(samples.wheel.rejects_an_unknown_pattern wheel ${cases}/bad_wheel_mistuning.toml
              "bad_wheel_mistuning.toml:4: wheel.mistuning = 'sinusoidal' \\(allowed: none, alternate, random, list\\)")
expect_exit_2(samples.wheel.rejects_a_negative_frequency wheel ${cases}/bad_wheel_frequency.toml
              "bad_wheel_frequency.toml: wheel.mistuning_list: blade 1's Delta omega/omega = -1.2[0-9]* must lie in")
expect_exit_2(samples.wheel.rejects_an_unknown_identification wheel ${cases}/bad_wheel_identification.toml
              "bad_wheel_identification.toml:4: wheel.identification = 'svd' \\(allowed: waves, blades\\)")

# `tdflutter wheel`: the row's free response on one process and (with MPI) on two and three,
# whose histories must be the one process's byte for byte; more processes than passages exit 2.
set(cli_wheel ${cases}/small_wheel.toml --v-star 1.0 --set wheel.free_cycles=4 --set unsteady.steps_per_cycle=40)
add_test(NAME cli.wheel.runs COMMAND tdflutter_cli wheel ${cli_wheel} --output ${CMAKE_CURRENT_BINARY_DIR}/wheel_cli_1)
set_tests_properties(cli.wheel.runs PROPERTIES FIXTURES_SETUP wheel_cli_1 ENVIRONMENT "${mpi_environment}"
                     PASS_REGULAR_EXPRESSION "free cycles, 1 process.*least stable coupled mode.*wrote")
if(TARGET tdflutter::mpi)
  foreach(ranks 2 3)
    tdflutter_mpi_test(cli.wheel.processes_${ranks} ${ranks} $<TARGET_FILE:tdflutter_cli> wheel ${cli_wheel}
                       --output ${CMAKE_CURRENT_BINARY_DIR}/wheel_cli_${ranks})
    set_tests_properties(cli.wheel.processes_${ranks} PROPERTIES FIXTURES_SETUP wheel_cli_${ranks}
                         PASS_REGULAR_EXPRESSION "${ranks} processes.*least stable coupled mode.*wrote")
    add_test(NAME cli.wheel.processes_${ranks}_match_one_process
             COMMAND ${CMAKE_COMMAND} -E compare_files ${CMAKE_CURRENT_BINARY_DIR}/wheel_cli_1/alpha_v1.0000.csv
                     ${CMAKE_CURRENT_BINARY_DIR}/wheel_cli_${ranks}/alpha_v1.0000.csv)
    set_tests_properties(cli.wheel.processes_${ranks}_match_one_process PROPERTIES FIXTURES_REQUIRED "wheel_cli_1;wheel_cli_${ranks}")
  endforeach()
  add_test(NAME cli.wheel.rejects_more_processes_than_passages
           COMMAND ${CMAKE_COMMAND} -DPROGRAM=${MPIEXEC_EXECUTABLE}
                   "-DCASE=${MPIEXEC_NUMPROC_FLAG};3;--oversubscribe;$<TARGET_FILE:tdflutter_cli>;wheel;${cases}/small_wheel.toml;--set;wheel.blades=2"
                   "-DEXPECT=3 processes for a row of 2 passages" -P ${cases}/expect_exit_2.cmake)
  set_tests_properties(cli.wheel.rejects_more_processes_than_passages PROPERTIES ENVIRONMENT "${mpi_environment}" PROCESSORS 2)
endif()
