# The library in layers (core ← physics ← io ← run, io ← analysis ← report) and the thin command line.
add_library(wavesph_core
  core/cell_index.cpp
  core/integrators.cpp
  core/particles.cpp
  core/radix_sort.cpp
  core/stepper.cpp)
target_include_directories(wavesph_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(wavesph_core PUBLIC OpenMP::OpenMP_CXX)

add_library(wavesph_physics
  physics/breakwater_formulas.cpp
  physics/diagnostics.cpp
  physics/invariant_monitor.cpp
  physics/force_analysis.cpp
  physics/linear_waves.cpp
  physics/second_order_waves.cpp
  physics/steady_wave.cpp
  physics/piston.cpp
  physics/caisson_force.cpp
  physics/wave_analysis.cpp
  physics/fluid_state.cpp
  physics/solver_registry.cpp)
target_link_libraries(wavesph_physics PUBLIC wavesph_core Eigen3::Eigen fmt::fmt)

add_library(wavesph_io
  io/build_id.cpp
  io/case_file.cpp
  io/checkpoint.cpp
  io/csv_series.cpp
  io/csv_table.cpp
  io/formulas_report.cpp
  io/geometry.cpp
  io/hdf5_snapshot.cpp
  io/hdf5_util.cpp
  io/json_writer.cpp
  io/plots.cpp
  io/toml_section.cpp
  io/wall_lattice.cpp)
target_link_libraries(wavesph_io PUBLIC wavesph_physics tomlplusplus::tomlplusplus fmt::fmt)
target_include_directories(wavesph_io PRIVATE ${HDF5_INCLUDE_DIRS})
target_link_libraries(wavesph_io PRIVATE ${HDF5_C_LIBRARIES})
target_include_directories(wavesph_io PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
# The build id (generated/build_id_value.hpp), refreshed at every build: see build_id.cmake.
add_custom_target(wavesph_build_id
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DBUILD_TYPE=${CMAKE_BUILD_TYPE}
          -DOUT=${CMAKE_CURRENT_BINARY_DIR}/generated/build_id_value.hpp -P ${CMAKE_CURRENT_SOURCE_DIR}/build_id.cmake
  BYPRODUCTS ${CMAKE_CURRENT_BINARY_DIR}/generated/build_id_value.hpp
  COMMENT "build id")
add_dependencies(wavesph_io wavesph_build_id)

# Running a case into a run directory: the time loop's driver, its outputs (the probes), progress and stop.
add_library(wavesph_run
  run/check_report.cpp
  run/probes.cpp
  run/progress.cpp
  run/run.cpp
  run/run_observer.cpp
  run/stop_signal.cpp)
target_link_libraries(wavesph_run PUBLIC wavesph_io fmt::fmt)
target_include_directories(wavesph_run PRIVATE ${HDF5_INCLUDE_DIRS})

# `wavesph analyze`: the analysis of a run directory's series (analysis/), and its reports (the run's and the
# sweep's, in io/ beside the other writers, a layer above the analysis they write).
add_library(wavesph_analysis analysis/run_analysis.cpp)
target_link_libraries(wavesph_analysis PUBLIC wavesph_io fmt::fmt)
add_library(wavesph_report
  io/report_text.cpp
  io/run_report.cpp
  io/sweep_report.cpp)
target_link_libraries(wavesph_report PUBLIC wavesph_analysis fmt::fmt)

# `wavesph calibrate`: runs of the flume without its structure and their analysis (calibration/).
add_library(wavesph_calibration calibration/calibrate.cpp)
target_link_libraries(wavesph_calibration PUBLIC wavesph_run wavesph_report fmt::fmt)

# The plotting script of `wavesph analyze`, compiled in (run on the interpreter's standard input).
set(ANALYZE_PLOTS_FILE ${PROJECT_SOURCE_DIR}/scripts/analyze_plots.py)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${ANALYZE_PLOTS_FILE})
file(READ ${ANALYZE_PLOTS_FILE} WAVESPH_ANALYZE_PLOTS)
configure_file(io/analyze_plots_script.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/io/analyze_plots_script.hpp @ONLY)

# The built-in demonstration case is cases/dam_break.toml, compiled in.
set(DEMO_CASE_FILE ${PROJECT_SOURCE_DIR}/cases/dam_break.toml)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${DEMO_CASE_FILE})
file(READ ${DEMO_CASE_FILE} WAVESPH_DEMO_CASE)
configure_file(app/demo_case.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/app/demo_case.hpp @ONLY)

add_executable(wavesph app/main.cpp)
target_include_directories(wavesph PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(wavesph PRIVATE wavesph_report wavesph_run wavesph_calibration CLI11::CLI11)
set_target_properties(wavesph PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
