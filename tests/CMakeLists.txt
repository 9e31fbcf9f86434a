find_package(GTest REQUIRED)
include(GoogleTest)

# One test binary per backend build, as in Cabana: the backend is the build's.
add_executable(poresph_tests
  main.cpp
  test_neighbors.cpp
  test_flows.cpp
  test_kernels.cpp
  test_conservation.cpp
  test_references.cpp
  test_steady_state.cpp
  test_shared_pass.cpp
  test_geometry.cpp
  test_guards.cpp
  test_stepping.cpp
  test_surface_quadrature.cpp
  test_modes.cpp
)
target_link_libraries(poresph_tests PRIVATE poresph::poresph GTest::gtest)
target_compile_options(poresph_tests PRIVATE -Wall -Wextra)
# Eigen's eigenvalue solver unoptimised makes the linear-mode tests take
# 10 minutes under the debug preset: optimise that file (sanitizers stay on).
set_source_files_properties(test_modes.cpp PROPERTIES COMPILE_OPTIONS "$<$<CONFIG:Debug>:-O2>")
# Discovery runs the binary: at test time (PRE_TEST), so a CUDA build compiles on a machine without a GPU.
gtest_discover_tests(poresph_tests TEST_PREFIX "${PORESPH_BACKEND}." DISCOVERY_TIMEOUT 60 DISCOVERY_MODE PRE_TEST)

# Regression tests of the real executable (CabanaPD style): the smoke case,
# output read back by h5py, and bad input rejected with one line and exit 2.
set(PORESPH_EXE $<TARGET_FILE:poresph>)
set(CLI_DIR ${CMAKE_CURRENT_SOURCE_DIR}/cli)
set(RUNS ${CMAKE_CURRENT_BINARY_DIR}/runs)
add_test(NAME ${PORESPH_BACKEND}.cli.smoke
         COMMAND ${PORESPH_EXE} run ${PROJECT_SOURCE_DIR}/cases/smoke.toml -o ${RUNS}/smoke --overwrite --quiet
                 --set output.plane_velocities=true)
set_tests_properties(${PORESPH_BACKEND}.cli.smoke PROPERTIES FIXTURES_SETUP smoke_run
                     PASS_REGULAR_EXPRESSION "completed.*")
add_test(NAME ${PORESPH_BACKEND}.cli.readback COMMAND /usr/bin/python3 ${CLI_DIR}/check_output.py ${RUNS}/smoke)
set_tests_properties(${PORESPH_BACKEND}.cli.readback PROPERTIES FIXTURES_REQUIRED smoke_run)
# The same with fixed particles, where the grid fields are the particles' own.
add_test(NAME ${PORESPH_BACKEND}.cli.smoke_fixed
         COMMAND ${PORESPH_EXE} run ${PROJECT_SOURCE_DIR}/cases/smoke.toml -o ${RUNS}/smoke_fixed --overwrite --quiet
                 --set numerics.particles=fixed)
set_tests_properties(${PORESPH_BACKEND}.cli.smoke_fixed PROPERTIES FIXTURES_SETUP smoke_fixed_run)
add_test(NAME ${PORESPH_BACKEND}.cli.readback_fixed COMMAND /usr/bin/python3 ${CLI_DIR}/check_output.py ${RUNS}/smoke_fixed)
set_tests_properties(${PORESPH_BACKEND}.cli.readback_fixed PROPERTIES FIXTURES_REQUIRED smoke_fixed_run)
# ParaView's pvpython (Debian python3-paraview, headless) opens the XDMF
# output with its default reader: cells, arrays against h5py, Threshold on
# the fluid, the grid fields as an image, a slice through them.
find_program(PVPYTHON pvpython)
if(PVPYTHON)
  set(PARAVIEW_CHECK ${PVPYTHON} ${CLI_DIR}/paraview_check.py)
else()
  set(PARAVIEW_CHECK sh -c "echo 'pvpython not found: install python3-paraview (cmake/install-deps.sh)'; exit 1" --)
endif()
add_test(NAME ${PORESPH_BACKEND}.cli.paraview COMMAND ${PARAVIEW_CHECK} ${RUNS}/smoke)
set_tests_properties(${PORESPH_BACKEND}.cli.paraview PROPERTIES FIXTURES_REQUIRED smoke_run)
add_test(NAME ${PORESPH_BACKEND}.cli.paraview_fixed COMMAND ${PARAVIEW_CHECK} ${RUNS}/smoke_fixed)
set_tests_properties(${PORESPH_BACKEND}.cli.paraview_fixed PROPERTIES FIXTURES_REQUIRED smoke_fixed_run)
add_test(NAME ${PORESPH_BACKEND}.cli.snapshot_3d
         COMMAND ${PORESPH_EXE} run ${PROJECT_SOURCE_DIR}/cases/sphere-3d-c0.393.toml -o ${RUNS}/snapshot_3d --overwrite
                 --quiet --set resolution.per_diameter=10 --set output.snapshot_interval=1)
set_tests_properties(${PORESPH_BACKEND}.cli.snapshot_3d PROPERTIES FIXTURES_SETUP snapshot_3d_run)
add_test(NAME ${PORESPH_BACKEND}.cli.paraview_3d COMMAND ${PARAVIEW_CHECK} ${RUNS}/snapshot_3d)
set_tests_properties(${PORESPH_BACKEND}.cli.paraview_3d PROPERTIES FIXTURES_REQUIRED snapshot_3d_run)
# A batch job (stderr not a terminal) gets plain progress lines, and each
# step's dt names the limit that bound it (not the clip to a sample time).
add_test(NAME ${PORESPH_BACKEND}.cli.batch_progress
         COMMAND ${PORESPH_EXE} run ${PROJECT_SOURCE_DIR}/cases/smoke.toml -o ${RUNS}/batch_progress --overwrite
                 --progress-interval 0.01)
set_tests_properties(${PORESPH_BACKEND}.cli.batch_progress PROPERTIES
                     PASS_REGULAR_EXPRESSION "\nporesph: +[0-9.]+% step [0-9]+ t=[^\n]* \\((acoustic|viscous|force)\\) U_s=[^\n]*\nporesph: +[0-9.]+% step")
# Units and regime: k in m^2, darcy and mD, k / d^2, Re and Ma with their
# definitions; a medium without an exact solution says so (no 0 % error).
add_test(NAME ${PORESPH_BACKEND}.cli.units_regime
         COMMAND ${PORESPH_EXE} run ${PROJECT_SOURCE_DIR}/cases/smoke.toml -o ${RUNS}/units_regime --overwrite --quiet
                 --set "cell.size=[0.014,0.021]" --set "run.end_time=0.005")
set_tests_properties(${PORESPH_BACKEND}.cli.units_regime PROPERTIES
                     PASS_REGULAR_EXPRESSION "k = [0-9.e+-]+ m\\^2 = [0-9.e+-]+ darcy = [0-9.e+-]+ mD\n  k / d\\^2 = [0-9.e+-]+ with the grain \\(Sauter\\) diameter d = 0.004 m.*no exact reference for this medium.*regime: Re = [0-9.e+-]+ \\(rho U_i d / mu, .*; Ma = [0-9.e+-]+ \\(max \\|u\\| / c\\)")
# check plans the run: the regime from a k estimate, and dt, steps and wall
# time from a short measured sample (marching and steady solver).
add_test(NAME ${PORESPH_BACKEND}.cli.check_plan_march
         COMMAND ${PORESPH_EXE} check ${PROJECT_SOURCE_DIR}/cases/smoke.toml --set run.steady_tolerance=0.001)
set_tests_properties(${PORESPH_BACKEND}.cli.check_plan_march PROPERTIES
                     PASS_REGULAR_EXPRESSION "particles: 732 fluid \\+ 48 solid.*memory: about.*plan:\n    estimate from the exact reference k = [0-9.e+-]+ m\\^2: U_s ~ .*regime: Re ~ [0-9.e+-]+ .*Ma ~ [0-9.e+-]+.*dt = [0-9.e+-]+ s \\(acoustic limit\\), [0-9.e+-]+ particle-steps/s measured.*to run.end_time = 0.02 s: [0-9.e+-]+ steps, about [0-9.e+-]+ s wall.*to steady state")
add_test(NAME ${PORESPH_BACKEND}.cli.check_plan_steady
         COMMAND ${PORESPH_EXE} check ${PROJECT_SOURCE_DIR}/cases/cylinder-2d-0.064.toml)
set_tests_properties(${PORESPH_BACKEND}.cli.check_plan_steady PROPERTIES
                     PASS_REGULAR_EXPRESSION "steady solver: pseudo time step [0-9.e+-]+ s, [0-9.e+-]+ s per iteration.*at most run.max_iterations = 50000 iterations: [0-9.e+-]+ s wall")
add_test(NAME ${PORESPH_BACKEND}.cli.no_overwrite
         COMMAND ${CLI_DIR}/expect.sh 2 "not empty.*--overwrite" ${PORESPH_EXE} run ${PROJECT_SOURCE_DIR}/cases/smoke.toml -o ${RUNS}/smoke)
set_tests_properties(${PORESPH_BACKEND}.cli.no_overwrite PROPERTIES FIXTURES_REQUIRED smoke_run)

# Each bad case: its name, the expected message, and the arguments applied
# to tests/cli/bad/base.toml.
function(add_bad_case name regex)
  add_test(NAME ${PORESPH_BACKEND}.cli.bad_${name}
           COMMAND ${CLI_DIR}/expect.sh 2 "bad/base.toml: ${regex}" ${PORESPH_EXE} check ${CLI_DIR}/bad/base.toml ${ARGN})
endfunction()
add_bad_case(unknown_key "key 'fluid.viscosty': unknown key \\(did you mean 'fluid.viscosity'\\?\\)" --set fluid.viscosty=2)
add_bad_case(wrong_type "key 'fluid.density': expected a number, got a string" --set fluid.density='heavy')
add_bad_case(negative_spacing "key 'resolution.spacing': expected a positive value" --set resolution.spacing=-0.001)
add_bad_case(non_finite "key 'fluid.viscosity': expected a finite number" --set fluid.viscosity=nan)
add_bad_case(grain_too_wide "key 'grain\\[0\\].diameter': grain of 0.004000 m is wider than the cell"
             --set "cell.size=[0.003,0.003]")
add_bad_case(fraction_too_high "key 'cell.solid_fraction': expected a value in \\(0, 0.785398\\]"
             --set cell.solid_fraction=0.8)
add_bad_case(gap_unresolved "key 'resolution.spacing': the gap of .* holds no fluid particle" --set resolution.spacing=0.0003
             --set "cell.size=[0.0042,0.0042]")
add_bad_case(bad_choice "key 'numerics.kernel': expected one of cubic_spline, quintic, wendland_c2, got 'gauss'"
             --set numerics.kernel=gauss)
add_bad_case(not_multiple "key 'resolution.spacing': cell side .* is not a whole number of spacings"
             --set resolution.spacing=0.0003)
add_bad_case(missing_end "key 'run.end_time': expected a positive value" --set run.end_time=0)
add_bad_case(steady_moving "key 'run.solver': steady needs numerics.particles = \"fixed\"" --set run.solver=steady)
add_bad_case(auto_sound_speed_moving "key 'fluid.sound_speed': auto needs numerics.particles" --set fluid.sound_speed=auto)
add_bad_case(bad_sound_speed_word "key 'fluid.sound_speed': expected a number or \"auto\", got 'fast'" --set fluid.sound_speed=fast)
add_bad_case(wrong_dimension "key 'scene.dimension': expected 2 or 3, got 4" --set scene.dimension=4)
add_bad_case(continued_marching "key 'numerics.wall_continuity': continued needs exact walls \\(numerics.wall_surface = \"exact\", grains or slabs\\) and run.solver = \"steady\""
             --set numerics.wall_continuity=continued)
add_bad_case(matched_exact "key 'numerics.grain_volume': matched needs numerics.wall_surface = \"lattice\""
             --set numerics.grain_volume=matched)
add_test(NAME ${PORESPH_BACKEND}.cli.bad_fraction_above_packing
         COMMAND ${CLI_DIR}/expect.sh 2 "fraction.toml: key 'cell.solid_fraction': expected a value in \\(0, 0.785398\\]"
                 ${PORESPH_EXE} check ${CLI_DIR}/bad/fraction.toml)
add_test(NAME ${PORESPH_BACKEND}.cli.bad_malformed
         COMMAND ${CLI_DIR}/expect.sh 2 "malformed.toml:1: malformed TOML" ${PORESPH_EXE} check ${CLI_DIR}/bad/malformed.toml)
add_test(NAME ${PORESPH_BACKEND}.cli.unwritable
         COMMAND ${CLI_DIR}/expect.sh 2 "/proc/poresph: cannot create output directory" ${PORESPH_EXE} run ${CLI_DIR}/bad/base.toml -o /proc/poresph)
add_test(NAME ${PORESPH_BACKEND}.cli.key_reference
         COMMAND ${CLI_DIR}/key_reference.sh ${PORESPH_EXE} ${PROJECT_SOURCE_DIR}/cases/README.md)
# The workflows end to end on the smoke case, reduced.
add_test(NAME ${PORESPH_BACKEND}.cli.darcy_fit
         COMMAND ${PORESPH_EXE} permeability ${PROJECT_SOURCE_DIR}/cases/smoke.toml --forces 4.9,9.8
                 --set run.end_time=0.05 -o ${RUNS}/darcy --overwrite)
set_tests_properties(${PORESPH_BACKEND}.cli.darcy_fit PROPERTIES
                     PASS_REGULAR_EXPRESSION "k = [0-9.e+-]+ m\\^2 = .* darcy = .* mD, relative residual")
add_test(NAME ${PORESPH_BACKEND}.cli.convergence
         COMMAND ${PORESPH_EXE} convergence ${PROJECT_SOURCE_DIR}/cases/smoke.toml --per-diameter 6,8
                 --set run.end_time=0.03 -o ${RUNS}/convergence --overwrite)
set_tests_properties(${PORESPH_BACKEND}.cli.convergence PROPERTIES PASS_REGULAR_EXPRESSION "\n +march +8 +780 +[0-9]+"
                     FIXTURES_SETUP convergence)
# Both solvers in one study (fixed particles), plotted on one figure.
add_test(NAME ${PORESPH_BACKEND}.cli.convergence_solvers
         COMMAND ${PORESPH_EXE} convergence ${PROJECT_SOURCE_DIR}/cases/smoke.toml --set numerics.particles=fixed
                 --per-diameter 6,8 --solvers march,steady --set run.end_time=0.3 -o ${RUNS}/convergence_solvers --overwrite)
set_tests_properties(${PORESPH_BACKEND}.cli.convergence_solvers PROPERTIES
                     PASS_REGULAR_EXPRESSION "\n +march +8 +772 .*\n +steady +8 +772 " FIXTURES_SETUP convergence_solvers)
# The plotting script on the workflows' output: each PNG is written and
# shows data (tests/cli/png_check.py: coloured pixels, not an empty frame).
set(PLOT /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tools/plot.py)
set(PNG_CHECK /usr/bin/python3 ${CLI_DIR}/png_check.py)
# A slice's colour bar alone has about 9000 coloured pixels: its image must
# hold far more; sparse point plots (one fraction in --quick) far fewer.
function(add_plot_test name fixture kind dir)
  set(pixels 2000)
  if(kind STREQUAL "slice")
    set(pixels 50000)
  endif()
  add_test(NAME ${PORESPH_BACKEND}.cli.plot_${name}
           COMMAND sh -c "\"$0\" \"$1\" ${kind} ${dir} ${dir}/${name}.png && \"$0\" \"$2\" --min-pixels ${pixels} ${dir}/${name}.png"
                   /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tools/plot.py ${CLI_DIR}/png_check.py)
  set_tests_properties(${PORESPH_BACKEND}.cli.plot_${name} PROPERTIES FIXTURES_REQUIRED ${fixture}
                       PASS_REGULAR_EXPRESSION "${name}.png: [0-9]+x[0-9]+ px, [0-9]+ coloured")
endfunction()
add_plot_test(convergence_solvers convergence_solvers convergence ${RUNS}/convergence_solvers)
set_tests_properties(${PORESPH_BACKEND}.cli.darcy_fit PROPERTIES FIXTURES_SETUP darcy)
add_plot_test(convergence convergence convergence ${RUNS}/convergence)
# Without an exact reference (a rectangular cell) the study says none and
# n/a, never a 0 % error, and its plot shows k itself.
add_test(NAME ${PORESPH_BACKEND}.cli.convergence_no_reference
         COMMAND ${PORESPH_EXE} convergence ${PROJECT_SOURCE_DIR}/cases/smoke.toml --per-diameter 8,16
                 --set "cell.size=[0.014,0.021]" --set run.end_time=0.01 -o ${RUNS}/convergence_no_reference --overwrite)
set_tests_properties(${PORESPH_BACKEND}.cli.convergence_no_reference PROPERTIES
                     PASS_REGULAR_EXPRESSION "\n +march +16 +[0-9]+ +[0-9]+ +[0-9.]+ +[0-9.e+-]+ +none +n/a +n/a\n"
                     FIXTURES_SETUP convergence_no_reference)
add_plot_test(convergence_no_reference convergence_no_reference convergence ${RUNS}/convergence_no_reference)
add_plot_test(darcy darcy darcy ${RUNS}/darcy)
add_plot_test(timeseries smoke_run timeseries ${RUNS}/smoke)
add_plot_test(slice smoke_run slice ${RUNS}/smoke)
add_plot_test(slice_3d snapshot_3d_run slice ${RUNS}/snapshot_3d)
add_plot_test(timeseries_steady snapshot_3d_run timeseries ${RUNS}/snapshot_3d)
# The paper's figures, reduced: runs, plots, and every PNG shows data.
foreach(fig fig2b fig3b fig4 fig6 fig6-2d slice)
  set(pixels 1000)
  if(fig MATCHES "^fig6")
    set(pixels 400)
  elseif(fig STREQUAL "slice")
    set(pixels 50000)
  endif()
  add_test(NAME ${PORESPH_BACKEND}.figures.${fig}
           COMMAND sh -c "env PORESPH=$0 FIGURES_OUT=$1 bash tools/figures.sh ${fig} --quick && \"$2\" \"$3\" --min-pixels ${pixels} $1/${fig}/*.png"
                   ${PORESPH_EXE} ${RUNS}/figures /usr/bin/python3 ${CLI_DIR}/png_check.py
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(${PORESPH_BACKEND}.figures.${fig} PROPERTIES PASS_REGULAR_EXPRESSION "${fig}[^\n]*\\.png\n.*figures in.*\\.png: [0-9]+x[0-9]+ px")
endforeach()
add_test(NAME ${PORESPH_BACKEND}.cli.steady_stop
         COMMAND ${PORESPH_EXE} run ${PROJECT_SOURCE_DIR}/cases/smoke.toml --set run.end_time=1.0
                 --set run.steady_tolerance=0.01 --set run.steady_window=0.02 -o ${RUNS}/steady --overwrite)
set_tests_properties(${PORESPH_BACKEND}.cli.steady_stop PROPERTIES PASS_REGULAR_EXPRESSION "smoke: steady on")
# Without run.steady_window the steady test follows the transient, not the
# end time: the smoke case on fixed particles with end_time 5 s stops well
# before the 0.5 s that a window of end_time / 20 needed.
add_test(NAME ${PORESPH_BACKEND}.cli.steady_window_from_physics
         COMMAND ${PORESPH_EXE} run ${PROJECT_SOURCE_DIR}/cases/smoke.toml --set numerics.particles=fixed
                 --set run.end_time=5 --set run.steady_tolerance=0.002 -o ${RUNS}/steady_window --overwrite --quiet)
set_tests_properties(${PORESPH_BACKEND}.cli.steady_window_from_physics PROPERTIES FIXTURES_SETUP steady_window)
add_test(NAME ${PORESPH_BACKEND}.cli.steady_window_stop
         COMMAND /usr/bin/python3 -c "import json,sys; r=json.load(open(sys.argv[1]+'/result.json')); t=r['simulated_time_s']; print('stopped at t = %.3f s, window %.4f s' % (t, r['scene']['run']['steady_window'])); sys.exit(not (r['status']=='steady' and t < 0.3))" ${RUNS}/steady_window)
set_tests_properties(${PORESPH_BACKEND}.cli.steady_window_stop PROPERTIES FIXTURES_REQUIRED steady_window)
# A run driven unstable (all four dt factors far too large) stops with exit 3,
# a one-line diagnosis and a final snapshot of the failing state.
add_test(NAME ${PORESPH_BACKEND}.cli.unstable_diagnosis
         COMMAND ${CLI_DIR}/expect.sh 3 "unstable run stopped at step [0-9]+, t = .*density deviation .* exceeds the bound.*particle [0-9]+ \\(fluid\\) at"
                 ${PORESPH_EXE} run ${PROJECT_SOURCE_DIR}/cases/smoke.toml --set numerics.cfl=4 --set numerics.viscous_number=1 --set numerics.force_number=1
                 --set numerics.damping_number=20 -o ${RUNS}/unstable --overwrite --quiet)
add_test(NAME ${PORESPH_BACKEND}.cli.unstable_snapshot
         COMMAND /usr/bin/python3 -c "import json,h5py,sys; r=json.load(open(sys.argv[1]+'/result.json')); assert r['status']=='unstable' and 'permeability' not in r; f=h5py.File(sys.argv[1]+'/snapshot_000001.h5'); assert f.attrs['step']==r['steps'], (f.attrs['step'], r['steps']); print('final snapshot at step', r['steps'])" ${RUNS}/unstable)
set_tests_properties(${PORESPH_BACKEND}.cli.unstable_snapshot PROPERTIES DEPENDS ${PORESPH_BACKEND}.cli.unstable_diagnosis)
# Physics regression on the real executable: the 2D square array at solid
# fraction 0.064 (8 particles per diameter, fixed particles, steady-state stop)
# against Sangani & Acrivos; measured -0.8 %.
add_test(NAME ${PORESPH_BACKEND}.cli.permeability_2d
         COMMAND ${PORESPH_EXE} run ${PROJECT_SOURCE_DIR}/cases/smoke.toml --set numerics.particles=fixed
                 --set run.end_time=0.3 --set run.steady_tolerance=0.002 --set run.steady_window=0.02
                 --set output.snapshot_interval=1 -o ${RUNS}/permeability_2d --overwrite --quiet)
set_tests_properties(${PORESPH_BACKEND}.cli.permeability_2d PROPERTIES FIXTURES_SETUP permeability_2d)
add_test(NAME ${PORESPH_BACKEND}.cli.permeability_2d_error
         COMMAND /usr/bin/python3 -c "import json,sys; k=json.load(open(sys.argv[1]+'/result.json'))['permeability']; e=k['relative_error']; print('k error against Sangani & Acrivos: %+.2f %%' % (100*e)); sys.exit(abs(e) > 0.02)" ${RUNS}/permeability_2d)
set_tests_properties(${PORESPH_BACKEND}.cli.permeability_2d_error PROPERTIES FIXTURES_REQUIRED permeability_2d)
# The steady solver's answer is the marching's (run to a 1e-5 steady
# tolerance) to better than the case's steady tolerance: the default 2D case
# at 16 per diameter and the 3D simple cubic array at 0.393, 10 per diameter.
add_test(NAME ${PORESPH_BACKEND}.cli.steady_solver_2d
         COMMAND /usr/bin/python3 ${CLI_DIR}/steady_vs_march.py ${PORESPH_EXE} ${PROJECT_SOURCE_DIR}/cases/cylinder-2d-0.064.toml
                 ${RUNS}/steady_solver_2d --set resolution.spacing=0.00025)
add_test(NAME ${PORESPH_BACKEND}.cli.steady_solver_3d
         COMMAND /usr/bin/python3 ${CLI_DIR}/steady_vs_march.py ${PORESPH_EXE} ${PROJECT_SOURCE_DIR}/cases/sphere-3d-c0.393.toml
                 ${RUNS}/steady_solver_3d --set resolution.per_diameter=10)
# A steady solve that cannot converge in its iterations says so (exit 5, the
# residual history) and reports no permeability.
add_test(NAME ${PORESPH_BACKEND}.cli.steady_not_converged
         COMMAND ${CLI_DIR}/expect.sh 5 "not converged in run.max_iterations = 20 iterations: relative residual .* \\(19\\); estimated error"
                 ${PORESPH_EXE} run ${PROJECT_SOURCE_DIR}/cases/cylinder-2d-0.064.toml --set run.solver=steady
                 --set run.max_iterations=20 -o ${RUNS}/steady_not_converged --overwrite --quiet)
add_test(NAME ${PORESPH_BACKEND}.cli.steady_not_converged_result
         COMMAND /usr/bin/python3 -c "import json,sys; r=json.load(open(sys.argv[1]+'/result.json')); assert r['status']=='not converged' and not r['steady_solver']['converged'] and 'permeability' not in r, r['status']; print('no k reported; residual', r['steady_solver']['relative_residual'])" ${RUNS}/steady_not_converged)
set_tests_properties(${PORESPH_BACKEND}.cli.steady_not_converged_result PROPERTIES DEPENDS ${PORESPH_BACKEND}.cli.steady_not_converged)
# Too low a sound speed (PySPH's lattice_cylinders at c = 4e-4 m/s, below its
# 5e-4): the steady state passes the density bound and the diagnosis names
# the sound speed Morris et al.'s criteria ask for; fluid.sound_speed = "auto"
# picks one. The steady state's deviation at 4e-4 m/s, 0.10 (OpenMP) and
# 0.12 (Serial) with the default exact walls, 0.062 with lattice walls, is
# well past the bound; the density converges slower than the momentum, so
# the backends stop at slightly different iterates and hints.
add_test(NAME ${PORESPH_BACKEND}.cli.sound_speed_hint
         COMMAND ${CLI_DIR}/expect.sh 3 "steady state with density deviation 0\\.(0[6-9]|1)[0-9]* beyond the bound.*the sound speed c = 0.0004 m/s is too low.*fluid.sound_speed = 0.001[0-9]+ m/s keeps delta near 0.01"
                 ${PORESPH_EXE} run ${PROJECT_SOURCE_DIR}/cases/lattice-cylinders-pysph.toml --set numerics.particles=fixed
                 --set run.solver=steady --set fluid.sound_speed=0.0004 -o ${RUNS}/sound_speed_hint --overwrite --quiet)
add_test(NAME ${PORESPH_BACKEND}.cli.sound_speed_auto
         COMMAND ${PORESPH_EXE} run ${PROJECT_SOURCE_DIR}/cases/cylinder-2d-0.064.toml --set fluid.sound_speed=auto
                 --set resolution.spacing=0.00025 -o ${RUNS}/sound_speed_auto --overwrite --quiet)
set_tests_properties(${PORESPH_BACKEND}.cli.sound_speed_auto PROPERTIES
                     PASS_REGULAR_EXPRESSION "sound speed auto: c = 11.71 m/s.*max density deviation [0-9.]+e-0[34]")
# Real media (tests/cli/real_media.py): image readers (crop, coarsening)
# against grains and presets, malformed files, supercells, tensor symmetry,
# channel and laminate images against their exact k, percolation and the
# throat check, mirrored and closed image boundaries, 10 000 grains and a
# lattice too large for the machine.
# The random packings against Kozeny-Carman (about 2 min) run in the OpenMP
# build only.
set(_media readers malformed supercell symmetry exact percolation boundaries scale)
if(PORESPH_BACKEND STREQUAL "OpenMP")
  list(APPEND _media packing)
endif()
foreach(media ${_media})
  add_test(NAME ${PORESPH_BACKEND}.media.${media}
           COMMAND /usr/bin/python3 ${CLI_DIR}/real_media.py ${PORESPH_EXE} ${RUNS}/media_${media} ${media})
endforeach()
# Faults (tests/cli/faults.py): bad command lines, a second run into a busy
# output directory, --overwrite, a full disk (a file-size limit), SIGINT and
# SIGTERM mid-run, JSON that parses, checkpoint and restart.
foreach(fault options directory disk signals json restart)
  add_test(NAME ${PORESPH_BACKEND}.faults.${fault}
           COMMAND /usr/bin/python3 ${CLI_DIR}/faults.py ${PORESPH_EXE} ${RUNS}/faults_${fault} ${fault})
endforeach()
# Exact walls (docs/walls.md): plane Poiseuille at offsets to the lattice,
# its velocities exact at every offset (rms error below 1e-3 %, the steady
# solve's tolerance; with a linear continuation of the deep solid particles
# they were 0.015-0.028 % at 32 spacings, falling at second order), and the
# square arrays at solid fractions 0.6 and 0.7 (throats 9.2 and 3.8
# spacings wide) within 1 % at 64 per diameter with the default pairing
# (numerics.wall_continuity = "auto" takes the continued profile there; with
# "wall" 0.7 is -4.7 to +1.9 % over placements), at three placements against
# the lattice, and 0.6 at 32 per diameter within 1 % at twelve.
add_test(NAME ${PORESPH_BACKEND}.walls.exact_offset
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/perf/wall_offset.py ${PORESPH_EXE} --spacings 16,32
                 --offsets 0,0.25,0.37,0.5 --surfaces exact --max-rms 0.001 --min-order 1.8 --work ${RUNS}/walls_offset)
# U_s over the true fluid region (analysis/surface_quadrature.hpp): within
# 0.05 % at 8 spacings across at every offset (measured up to 0.022 %, the
# cut cells' sub-point sampling), falling at order 1.5 or more from 16 to 32
# where it is above the solve's tolerance.
add_test(NAME ${PORESPH_BACKEND}.walls.exact_flux
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/perf/wall_offset.py ${PORESPH_EXE} --spacings 8,16,32
                 --offsets 0,0.25,0.37,0.45,0.5 --surfaces exact --max-us 0.05 --min-us-order 1.5 --work ${RUNS}/walls_flux)
# The lattice phase (resolution.lattice_shift, convergence --shifts): a
# whole-spacing shift is a translation (k to round-off), a part-spacing one
# moves the grain, and the study's mean and standard error are its runs'.
add_test(NAME ${PORESPH_BACKEND}.walls.lattice_shift
         COMMAND /usr/bin/python3 ${CLI_DIR}/lattice_shift.py ${PORESPH_EXE} ${PROJECT_SOURCE_DIR}/cases/cylinder-2d-0.064.toml
                 ${RUNS}/lattice_shift)
set_tests_properties(${PORESPH_BACKEND}.walls.lattice_shift PROPERTIES FIXTURES_SETUP lattice_shift)
add_plot_test(convergence_shifts lattice_shift convergence ${RUNS}/lattice_shift/study)
add_test(NAME ${PORESPH_BACKEND}.cli.bad_shift_slab
         COMMAND ${CLI_DIR}/expect.sh 2 "poiseuille-2d.toml: key 'resolution.lattice_shift': moves grains only"
                 ${PORESPH_EXE} check ${PROJECT_SOURCE_DIR}/cases/poiseuille-2d.toml --set "resolution.lattice_shift=[0.5,0]")
# numerics.wall_margin: its range, and a margin of half a spacing takes the
# channel's fluid row nearest a wall (240 fluid particles at the default).
add_test(NAME ${PORESPH_BACKEND}.cli.bad_wall_margin
         COMMAND ${CLI_DIR}/expect.sh 2 "poiseuille-2d.toml: key 'numerics.wall_margin': expected 0.05 to 0.5 spacings"
                 ${PORESPH_EXE} check ${PROJECT_SOURCE_DIR}/cases/poiseuille-2d.toml --set numerics.wall_margin=0.01)
add_test(NAME ${PORESPH_BACKEND}.walls.margin
         COMMAND ${PORESPH_EXE} check ${PROJECT_SOURCE_DIR}/cases/poiseuille-2d.toml --set numerics.wall_margin=0.5)
set_tests_properties(${PORESPH_BACKEND}.walls.margin PROPERTIES PASS_REGULAR_EXPRESSION "particles: 232 fluid \\+ 48 solid")
add_test(NAME ${PORESPH_BACKEND}.walls.exact_throat
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/perf/throat_convergence.py ${PORESPH_EXE} --fractions 0.6,0.7
                 --per-diameter 64 --surfaces exact --shifts 3 --max-error 1
                 --work ${RUNS}/walls_throat)
add_test(NAME ${PORESPH_BACKEND}.walls.exact_placements
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/perf/throat_convergence.py ${PORESPH_EXE} --fractions 0.6
                 --per-diameter 32 --surfaces exact --shifts 12 --max-error 1
                 --work ${RUNS}/walls_placements)
# numerics.wall_continuity = "auto": continued where the grains' surfaces
# (periodic images included) are 2 spacings apart or more, wall below (the
# 2D array at 0.7: a gap of 2.35 spacings at 42 across the cell, 1.9 at 34;
# touching spheres).
foreach(choice "continued;0.00010088035958700908;at least" "wall;0.0001246169147839524;below")
  list(GET choice 0 pairing)
  list(GET choice 1 spacing)
  list(GET choice 2 relation)
  add_test(NAME ${PORESPH_BACKEND}.walls.auto_${pairing}
           COMMAND ${PORESPH_EXE} check ${PROJECT_SOURCE_DIR}/cases/cylinder-2d-0.064.toml
                   --set cell.solid_fraction=0.7 --set resolution.spacing=${spacing})
  set_tests_properties(${PORESPH_BACKEND}.walls.auto_${pairing} PROPERTIES PASS_REGULAR_EXPRESSION
                       "numerics.wall_continuity = \"auto\": ${pairing} \\(narrowest gap between grains [0-9.]+ spacings, ${relation} 2\\)")
endforeach()
add_test(NAME ${PORESPH_BACKEND}.walls.auto_touching
         COMMAND ${PORESPH_EXE} check ${PROJECT_SOURCE_DIR}/cases/sphere-3d-c0.5236.toml --set resolution.per_diameter=10
                 --set fluid.sound_speed=auto --set run.solver=steady)
set_tests_properties(${PORESPH_BACKEND}.walls.auto_touching PROPERTIES PASS_REGULAR_EXPRESSION
                     "grains touch or overlap .*numerics.wall_continuity = \"auto\": wall \\(narrowest gap between grains 0 spacings, below 2\\)")
# run.stop_on_stall: the continued pairing in a touching 3D array, shifted
# against the lattice, stalls (docs/walls.md); the steady solver stops at the
# first check instead of spending run.max_iterations.
add_test(NAME ${PORESPH_BACKEND}.walls.continued_stall
         COMMAND ${CLI_DIR}/expect.sh 5 "stalled after 2000 iterations .*numerics.wall_continuity = \"wall\" converges"
                 ${PORESPH_EXE} run ${PROJECT_SOURCE_DIR}/cases/sphere-3d-c0.5236.toml --set resolution.per_diameter=10
                 --set "resolution.lattice_shift=[0.819172513396164, 0.6710436067037887, 0.5497004779019696]"
                 --set fluid.sound_speed=auto --set run.solver=steady --set numerics.wall_continuity=continued
                 -o ${RUNS}/continued_stall --overwrite -q)
# The reduced stress suite (cases/stress/run.sh --reduced): stiff and extreme
# cases, each a pass only when stable and bounded or stopped with a diagnosis.
add_test(NAME ${PORESPH_BACKEND}.stress.reduced COMMAND bash cases/stress/run.sh --reduced ${PORESPH_EXE}
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
# The build accepts a user's newer-major Kokkos and rejects one before 3.4
# (configure only, against copies of this build's Kokkos; host backends).
# find_package(poresph) against the installed tree: a small project builds
# and runs (OpenMP build only: it compiles the solver once more).
if(_poresph_backend STREQUAL "OPENMP")
  add_test(NAME ${PORESPH_BACKEND}.cmake.downstream
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cmake/downstream.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR}
                   ${Kokkos_DIR} ${CMAKE_CXX_COMPILER} ${PROJECT_SOURCE_DIR}/cases/smoke.toml)
  set_tests_properties(${PORESPH_BACKEND}.cmake.downstream PROPERTIES
                       PASS_REGULAR_EXPRESSION "downstream: 780 particles, 20 steps to t = ")
endif()
if(NOT _poresph_backend STREQUAL "CUDA")
  add_test(NAME ${PORESPH_BACKEND}.cmake.kokkos_versions
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cmake/kokkos_versions.sh ${Kokkos_DIR} ${PROJECT_SOURCE_DIR} ${PORESPH_BACKEND})
endif()

# When ctest runs several tests at once (the Serial preset), the longest
# start first, so that none is left running alone at the end: their cost
# is their Serial seconds in CI.
foreach(test_cost media.scale:146 stress.reduced:55 walls.exact_throat:39 faults.restart:34 figures.fig4:28)
  string(REPLACE ":" ";" test_cost ${test_cost})
  list(GET test_cost 0 name)
  list(GET test_cost 1 cost)
  set_tests_properties(${PORESPH_BACKEND}.${name} PROPERTIES COST ${cost})
endforeach()
