# The command-line layer: reads input files into the modules' parameter structs, runs them and
# writes their outputs. A library so that tests can drive the commands without a process.
add_library(stresswave_cli
  toml_reader.cpp
  output_file.cpp
  scene_reader.cpp
  shadowgraph_reader.cpp
  shadowgraph_output.cpp
  shadowgraph_calibration.cpp
  sim_command.cpp
  run_summary.cpp
  study_file.cpp
  study_sweep.cpp
  study_capture.cpp
  study_measures.cpp
  study_analysis.cpp
  study_peer.cpp
  study_runner.cpp
  study_output.cpp
  study_command.cpp
  trace_command.cpp
  gauge_command.cpp
  gauge_config.cpp
  gauge_output_file.cpp
  photo_command.cpp
  calibration_reader.cpp
  paper_numbers.cpp
  snapshot_choice.cpp
  run_scene.cpp
  synthetic_photograph.cpp
  front_matching.cpp
  front_velocity.cpp
  side_by_side_panel.cpp
  report_velocities.cpp
  report_charts.cpp
  report_html.cpp
  photo_comparison.cpp
  report_command.cpp
)
target_include_directories(stresswave_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(stresswave_cli
  PUBLIC stresswave_sim stresswave_gauges stresswave_imaging tomlplusplus::tomlplusplus
  PRIVATE CLI11::CLI11 nlohmann_json::nlohmann_json fmt::fmt GSL::gsl)
target_compile_definitions(stresswave_cli PRIVATE STRESSWAVE_SOURCE_DIR="${STRESSWAVE_SOURCE_DIR}")

add_executable(stresswave main.cpp)
target_link_libraries(stresswave PRIVATE stresswave_cli CLI11::CLI11)
