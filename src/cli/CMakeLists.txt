add_executable(zumotwin
  main.cpp
  run_command.cpp
  list_command.cpp
  bench_command.cpp
  render_command.cpp
  render_bench_command.cpp
  teach_command.cpp
  field_command.cpp
  experiment_command.cpp
  report_command.cpp
  camera_check_command.cpp
  kinematic_command.cpp
  world_options.cpp
  skirt_command.cpp
  skirt_bench_command.cpp
  python_tools.cpp)
target_link_libraries(zumotwin PRIVATE
  zt_tools
  zt_experiment
  zt_sim
  zt_sensors
  zt_sensors_rendered
  zt_render
  zt_vision
  zt_description
  zt_skirt
  zt_core
  CLI11::CLI11)
set_target_properties(zumotwin PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

# `cmake --build build --target bench` prints the real-time-factor table (not a test).
add_custom_target(bench COMMAND $<TARGET_FILE:zumotwin> bench WORKING_DIRECTORY ${ZUMOTWIN_SOURCE_ROOT}
                  DEPENDS zumotwin USES_TERMINAL)
