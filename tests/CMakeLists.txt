# GoogleTest suites mirroring the source tree; every test goes through ctest.
include(GoogleTest)
function(wavetank_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE wavetank::run GTest::gtest GTest::gtest_main)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT "WAVETANK_SOURCE=${PROJECT_SOURCE_DIR}")
endfunction()

# Output paths, the lock, partial directories and the commit (io/output_dir.hpp);
# the .npy reader and streamed writer, the TOML guard, the output estimate.
wavetank_test(io_test io/output_dir_test.cpp io/pgm_test.cpp io/npy_test.cpp io/scene_guard_test.cpp)

wavetank_test(models_test
  models/spring_mass_test.cpp
  models/scene_test.cpp
  models/model_physics_test.cpp
  models/water_features_test.cpp)
# The free edge: momenta of an isolated grid, refusals.
wavetank_test(free_edge_test models/free_edge_test.cpp)
# The height-field models: wave equation and iWave (fast = clear, energy, walls,
# dispersion, convergence, kernel error, refusals, masks).
wavetank_test(height_fields_test models/wave_equation_test.cpp models/iwave_test.cpp models/iwave_walls_test.cpp)
target_link_libraries(height_fields_test PRIVATE wavetank::reference)

# Reflecting islands ([[constraint]] kind = "wall"): wave equation and shallow water.
wavetank_test(walls_test models/walls_test.cpp)
target_link_libraries(walls_test PRIVATE wavetank::reference)

# The shallow-water model: balance, conservation, dispersion, refusals, dam breaks,
# the fast pass equal to the clear one.
wavetank_test(shallow_water_test models/shallow_water_test.cpp models/shallow_water_dam_break_test.cpp
  models/shallow_water_fast_test.cpp)
target_link_libraries(shallow_water_test PRIVATE wavetank::reference)
add_test(NAME cli.simulate_shallow_water COMMAND ${CMAKE_COMMAND}
  -DCLI=$<TARGET_FILE:wavetank-cli> -DSRC=${PROJECT_SOURCE_DIR} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli_swe
  -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/shallow_water.cmake)

# The command-line program end to end: bad input exits 2 and writes nothing.
add_test(NAME cli.bad_input COMMAND ${CMAKE_COMMAND}
  -DCLI=$<TARGET_FILE:wavetank-cli> -DSRC=${PROJECT_SOURCE_DIR} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli_work
  -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/bad_input.cmake)
add_test(NAME cli.simulate_paper COMMAND ${CMAKE_COMMAND}
  -DCLI=$<TARGET_FILE:wavetank-cli> -DSRC=${PROJECT_SOURCE_DIR} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli_sim
  -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/simulate.cmake)
# The output rules (io/output_dir.hpp) end to end: refused paths exit 2 and
# leave everything intact; --force, the lock, killed runs, mesh, REPORT.md.
if(Python3_Interpreter_FOUND)
  add_test(NAME cli.output_rules COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/cli/output_rules.py
    $<TARGET_FILE:wavetank-cli> $<TARGET_FILE:paper_scene> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/output_rules)
  set_tests_properties(cli.output_rules PROPERTIES TIMEOUT 600)
  # record.velocity: velocities.npy against central differences of the
  # positions (spring-mass, shallow water, the lattice reference)
  add_test(NAME cli.velocity COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/cli/velocity.py
    $<TARGET_FILE:wavetank-cli> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/velocity_work)
  # `wavetank export` (XDMF + HDF5 read back with h5py, glTF against the spec's
  # rules) and `mesh`'s normals: the files hold the result's data
  add_test(NAME cli.export COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/cli/export.py
    $<TARGET_FILE:wavetank-cli> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/export_work)
  # `wavetank render --mp4`: one video frame per snapshot (ffprobe), the refusals
  add_test(NAME cli.render_mp4 COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/cli/render.py
    $<TARGET_FILE:wavetank-cli> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/render_work)
  set_tests_properties(cli.render_mp4 PROPERTIES SKIP_REGULAR_EXPRESSION "RENDER_TEST_SKIPPED")
  # `wavetank advise`: bad input, the choice rule, agreement with results/models
  add_test(NAME cli.advise COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/cli/advise.py
    $<TARGET_FILE:wavetank-cli> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/advise_work)
  # the figures' provenance footer under every axis label, whatever the layout
  add_test(NAME experiments.plot_footer COMMAND ${Python3_EXECUTABLE}
    ${CMAKE_CURRENT_SOURCE_DIR}/experiments/plot_footer.py ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/plot_footer)
endif()

wavetank_test(surface_test surface/surface_test.cpp surface/export_test.cpp)
target_link_libraries(surface_test PRIVATE wavetank::surface)
wavetank_test(render_test surface/render_test.cpp)
target_link_libraries(render_test PRIVATE wavetank::render)
# the libpng reader on files of other writers, refusals (app/render/png.cpp)
wavetank_test(png_test surface/png_test.cpp)
target_link_libraries(png_test PRIVATE wavetank::image PNG::PNG)
add_executable(view_shot_check surface/view_shot_check.cpp)
target_link_libraries(view_shot_check PRIVATE wavetank_image)
add_test(NAME cli.view_xvfb COMMAND ${CMAKE_COMMAND}
  -DCLI=$<TARGET_FILE:wavetank-cli> -DCHECK=$<TARGET_FILE:view_shot_check> -DSRC=${PROJECT_SOURCE_DIR}
  -DWORK=${CMAKE_CURRENT_BINARY_DIR}/view_work -DSANITIZE=${WAVETANK_SANITIZE}
  -P ${CMAKE_CURRENT_SOURCE_DIR}/surface/view.cmake)
set_tests_properties(cli.view_xvfb PROPERTIES SKIP_REGULAR_EXPRESSION "VIEW_TEST_SKIPPED")
wavetank_test(kernels_test kernels/kernels_test.cpp)
wavetank_test(kernels_approx_test kernels/approx_test.cpp kernels/shade_test.cpp)
target_link_libraries(kernels_approx_test PRIVATE wavetank::surface)
if(WAVETANK_NATIVE)
  # the AVX2 path of the fast kernels, which a native AVX-512 build never compiles
  add_test(NAME kernels.avx2_build COMMAND ${CMAKE_COMMAND}
    -DSRC=${PROJECT_SOURCE_DIR} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/avx2_build -DGEN=${CMAKE_GENERATOR}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/kernels/portable_build.cmake)
  set_tests_properties(kernels.avx2_build PROPERTIES SKIP_REGULAR_EXPRESSION "PORTABLE_TEST_SKIPPED" TIMEOUT 1200)
endif()
wavetank_test(reference_test reference/lattice_test.cpp reference/nonlinear_test.cpp reference/water_test.cpp
  reference/lattice_dispersion_test.cpp reference/water_waves_test.cpp reference/dam_break_test.cpp
  reference/advice_test.cpp reference/maccamy_fuchs_test.cpp)
target_link_libraries(reference_test PRIVATE wavetank::reference)
target_sources(reference_test PRIVATE reference/eigen_basis_test.cpp)
target_sources(reference_test PRIVATE reference/model_damping_test.cpp)
# the same false -Wmaybe-uninitialized of GCC 12's AVX-512 intrinsics as in
# reference/CMakeLists.txt, from Eigen's dense products in this test
set_source_files_properties(reference/eigen_basis_test.cpp PROPERTIES COMPILE_OPTIONS -Wno-maybe-uninitialized)
add_test(NAME cli.reference_compare COMMAND ${CMAKE_COMMAND}
  -DCLI=$<TARGET_FILE:wavetank-cli> -DSRC=${PROJECT_SOURCE_DIR} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli_ref
  -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/reference.cmake)
# Integrators: orders, tolerances, conservation, constraints, failures, agreement.
wavetank_test(integrators_test
  integrators/convergence_test.cpp
  integrators/conservation_test.cpp
  integrators/registry_test.cpp
  integrators/cross_library_test.cpp
  integrators/fused_adapter_test.cpp
  integrators/trigonometric_test.cpp
  integrators/real_time_methods_test.cpp
  integrators/schur_test.cpp)
# the trigonometric method is judged against the exact lattice (LinearReference)
target_link_libraries(integrators_test PRIVATE wavetank::reference)
# The scene key table of experiments/scenes/README.md is the generated one.
add_test(NAME cli.scene_keys_readme COMMAND $<TARGET_FILE:wavetank-cli> keys --check
  ${PROJECT_SOURCE_DIR}/experiments/scenes/README.md)
# The driver: the same problem for every method (constraint schedule); the
# sweep plan; recorded velocities.
wavetank_test(run_test run/constraint_schedule_test.cpp run/recording_test.cpp run/frame_rate_test.cpp
  run/sweep_plan_test.cpp run/velocity_test.cpp)
# The instability detector at 0.999 and 1.01 of an exactly known limit.
wavetank_test(detector_test run/detector_test.cpp)
# The growth bound of runs driven from rest by wave makers.
wavetank_test(driven_test run/driven_test.cpp)
target_link_libraries(detector_test PRIVATE wavetank::reference)
# The detector's trip step past the limit, damped, against its prediction.
wavetank_test(detector_lag_test run/detector_lag_test.cpp)
target_link_libraries(detector_lag_test PRIVATE wavetank::reference)
# The dispersion experiment's GSL fit of the lattice to water.
wavetank_test(experiments_test experiments/water_fit_test.cpp ${PROJECT_SOURCE_DIR}/experiments/dispersion/water_fit.cpp
  experiments/stability_bracket_test.cpp experiments/omega_max_test.cpp)
target_link_libraries(experiments_test PRIVATE wavetank::reference GSL::gsl)
# `wavetank sweep`: locally, and as a job array on a one-node Slurm cluster (label slurm).
add_subdirectory(sweep)
# Bad-input catalogue, kill and concurrency, determinism, memory, progress.
add_subdirectory(reliability)
# Fuzz targets of the scene, .npy and PGM readers: corpus replays here, libFuzzer runs under -L fuzz.
add_subdirectory(fuzz)
# The installed CMake package used from a project outside (find_package(wavetank)).
add_subdirectory(package)
