find_package(GTest REQUIRED)
include(GoogleTest)

# Unit tests: tests/<layer>/test_<file>.cpp mirrors src/<layer>/<file>.
add_executable(wavesph_unit_tests
  core/test_cell_index.cpp
  core/test_radix_sort.cpp
  core/test_neighbour_loop.cpp
  core/test_integrators.cpp
  physics/test_kernels.cpp
  physics/test_linear_waves.cpp
  physics/test_piston.cpp
  physics/test_second_order_waves.cpp
  physics/test_steady_wave.cpp
  calibration/test_calibrate.cpp
  physics/test_repulsive_wall.cpp
  physics/test_dummy_wall.cpp
  physics/test_free_surface.cpp
  physics/test_point_pressure.cpp
  physics/test_wave_analysis.cpp
  physics/test_breakwater_formulas.cpp
  physics/test_force_analysis.cpp
  physics/test_pair_symmetry.cpp
  physics/test_kernel_correction.cpp
  physics/test_density_diffusion.cpp
  physics/test_caisson_force.cpp
  physics/test_wcsph_forces.cpp
  physics/test_eos.cpp
  physics/test_sps.cpp
  physics/test_shepard_filter.cpp
  physics/test_invariant_monitor.cpp
  io/test_case_file.cpp
  io/test_geometry.cpp
  io/test_wall_lattice.cpp
  io/test_checkpoint.cpp
  io/test_formulas_report.cpp
  io/test_csv_table.cpp
  io/test_json_writer.cpp
  run/test_run.cpp
  io/test_run_report.cpp
  io/test_sweep_report.cpp
  analysis/test_run_analysis.cpp
  analysis/synthetic_run.cpp)
target_include_directories(wavesph_unit_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})  # analysis/synthetic_run.hpp
target_link_libraries(wavesph_unit_tests PRIVATE wavesph_report wavesph_run wavesph_calibration GTest::gtest_main)
target_compile_definitions(wavesph_unit_tests PRIVATE WAVESPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           WAVESPH_TEST_OUTPUT="${CMAKE_CURRENT_BINARY_DIR}/unit")
# One OpenMP thread per test: ctest -j2 runs two side by side (more threads than cores makes OpenMP's
# barriers spin); the determinism test asks for 1 and 2 threads itself.
gtest_discover_tests(wavesph_unit_tests DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT OMP_NUM_THREADS=1)

# Regression tests: whole runs against analytic solutions and the reference data.
add_executable(wavesph_regression_tests
  regression/test_still_tank.cpp
  regression/test_dam_break.cpp
  regression/test_dam_break_impact.cpp
  regression/test_determinism.cpp
  regression/test_policies.cpp
  regression/test_restart.cpp
  regression/test_list_skin.cpp
  regression/run_helpers.cpp)
target_link_libraries(wavesph_regression_tests PRIVATE wavesph_run GTest::gtest_main)
target_compile_definitions(wavesph_regression_tests PRIVATE WAVESPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           WAVESPH_TEST_OUTPUT="${CMAKE_CURRENT_BINARY_DIR}/runs")
gtest_discover_tests(wavesph_regression_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS regression
                     ENVIRONMENT OMP_NUM_THREADS=1)

# The command line: exit status and one-line messages.
add_test(NAME cli COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/app/test_cli.sh $<TARGET_FILE:wavesph>
         ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/cli)
add_test(NAME cli_analyze COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/app/test_analyze.sh $<TARGET_FILE:wavesph>
         ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/cli_analyze)
# scripts/study.sh: the study in one command that an interruption does not lose (two tiny cases, ~30 s).
add_test(NAME cli_study COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/app/test_study.sh $<TARGET_FILE:wavesph>
         ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/cli_study)
set_tests_properties(cli_study PROPERTIES ENVIRONMENT OMP_NUM_THREADS=1)
# The study on a real Slurm started on this machine (tests/slurm/local_slurm.sh): three tiny cases, each
# stopped by its time limit, requeued and resumed (about 3.5 min, half of it waiting on Slurm's timers).
# Status 77 where no Slurm can be started: reported as skipped, with the reason. COST: started among the
# first, since its waiting leaves the processors to the other tests.
add_test(NAME cli_study_slurm COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/slurm/test_study_slurm.sh $<TARGET_FILE:wavesph>
         ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/cli_study_slurm)
set_tests_properties(cli_study_slurm PROPERTIES ENVIRONMENT OMP_NUM_THREADS=1 SKIP_RETURN_CODE 77 COST 3000
                     TIMEOUT 1500)

# A --gtest_filter that matches no test (a name misspelt here) runs nothing and exits 0: fail it.
set(no_test_ran "\\[==========\\] 0 tests from 0 test suites ran")

# The wave flume: each run is one test (one thread each, so that ctest -j2 runs two side by side); the
# absorption comparison needs both absorption runs (CTest fixtures).
add_executable(wavesph_flume_tests regression/test_flume.cpp regression/run_helpers.cpp)
target_link_libraries(wavesph_flume_tests PRIVATE wavesph_run GTest::gtest_main)
target_compile_definitions(wavesph_flume_tests PRIVATE WAVESPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           WAVESPH_TEST_OUTPUT="${CMAKE_CURRENT_BINARY_DIR}/runs")
foreach(t GenerationWavelengthAndHeightAtThePaddle AbsorptionOnRun AbsorptionOffRun AbsorptionKeepsTheWaveInFrontOfTheWallSteady)
  add_test(NAME Flume.${t} COMMAND wavesph_flume_tests --gtest_filter=Flume.${t})
  set_tests_properties(Flume.${t} PROPERTIES LABELS regression ENVIRONMENT OMP_NUM_THREADS=1 COST 1000
                       FAIL_REGULAR_EXPRESSION "${no_test_ran}")
endforeach()
# COST: ctest -j2 starts the longest first. The generation run (about 6 min) goes beside the two absorption
# runs (about 3.5 min each, one after the other); the short tests fill in after it.
set_tests_properties(Flume.GenerationWavelengthAndHeightAtThePaddle PROPERTIES COST 2000)
set_tests_properties(Flume.AbsorptionOnRun Flume.AbsorptionOffRun PROPERTIES FIXTURES_SETUP flume_absorption)
set_tests_properties(Flume.AbsorptionKeepsTheWaveInFrontOfTheWallSteady PROPERTIES FIXTURES_REQUIRED flume_absorption)

# The breakwater: each run is one test, as for the flume.
add_executable(wavesph_breakwater_tests regression/test_breakwater.cpp regression/run_helpers.cpp)
target_link_libraries(wavesph_breakwater_tests PRIVATE wavesph_report wavesph_run GTest::gtest_main)
target_compile_definitions(wavesph_breakwater_tests PRIVATE WAVESPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           WAVESPH_TEST_OUTPUT="${CMAKE_CURRENT_BINARY_DIR}/runs")
foreach(t StillWaterForceAndPressureProfileAreHydrostatic StillWaterIsHydrostaticWithTheWavesPreset DemoCase8RunsThroughAnalyze
          DemoResumedFromItsLastButOneCheckpointGivesTheSameBits)
  add_test(NAME Breakwater.${t} COMMAND wavesph_breakwater_tests --gtest_filter=Breakwater.${t})
  set_tests_properties(Breakwater.${t} PROPERTIES LABELS regression ENVIRONMENT OMP_NUM_THREADS=1 COST 500
                       FAIL_REGULAR_EXPRESSION "${no_test_ran}")
endforeach()
# The demo run (about 6 min) first after the fixtures, beside the flume generation run.
set_tests_properties(Breakwater.DemoCase8RunsThroughAnalyze PROPERTIES COST 3000 FIXTURES_SETUP breakwater_demo)
set_tests_properties(Breakwater.DemoResumedFromItsLastButOneCheckpointGivesTheSameBits PROPERTIES
                     FIXTURES_REQUIRED breakwater_demo PROCESSORS 2)

# The wave calibration of the demo's flume: two or three runs of about a minute each on one thread; started
# early (COST) so that it does not run alone at the end.
add_executable(wavesph_calibration_tests regression/test_calibration.cpp regression/run_helpers.cpp)
target_link_libraries(wavesph_calibration_tests PRIVATE wavesph_calibration GTest::gtest_main)
target_compile_definitions(wavesph_calibration_tests PRIVATE WAVESPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           WAVESPH_TEST_OUTPUT="${CMAKE_CURRENT_BINARY_DIR}/runs")
add_test(NAME Calibration.TheDemoFlumeReachesTheTargetHeightWithinTwoPercent COMMAND wavesph_calibration_tests
         --gtest_filter=Calibration.TheDemoFlumeReachesTheTargetHeightWithinTwoPercent)
set_tests_properties(Calibration.TheDemoFlumeReachesTheTargetHeightWithinTwoPercent PROPERTIES LABELS regression
                     ENVIRONMENT OMP_NUM_THREADS=1 COST 1500 FAIL_REGULAR_EXPRESSION "${no_test_ran}")

# Checkpoints from the command line: SIGTERM, SIGKILL at random instants (tests/app/test_checkpoint.sh).
add_test(NAME cli_checkpoint COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/app/test_checkpoint.sh $<TARGET_FILE:wavesph>
         ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/cli_checkpoint)
set_tests_properties(cli_checkpoint PROPERTIES ENVIRONMENT OMP_NUM_THREADS=1)
# A full disk (a tmpfs in a mount namespace of unshare); status 77, reported as skipped, where that is not
# allowed.
add_test(NAME cli_full_disk COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/app/test_full_disk.sh $<TARGET_FILE:wavesph>
         ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/cli_full_disk)
set_tests_properties(cli_full_disk PROPERTIES ENVIRONMENT OMP_NUM_THREADS=1 SKIP_RETURN_CODE 77)

# The stress suite's short version (tests/stress/stress.py; scripts/stress.sh runs the full one): each run
# ends stable or stopped by the invariant monitor with its message, never a crash, a hang or silent garbage.
add_test(NAME stress_short COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/stress/stress.py
         $<TARGET_FILE:wavesph> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/stress --short)
set_tests_properties(stress_short PROPERTIES ENVIRONMENT OMP_NUM_THREADS=1 PROCESSORS 2 COST 2000 TIMEOUT 1200)
