# Fuzz targets for every loader and the command line (fuzz/README.md). Each target's source is
# built twice: with ZUMOTWIN_FUZZ (clang, -fsanitize=fuzzer,address,undefined) as a libFuzzer
# binary that scripts/fuzz.sh runs, and always as <target>_replay, which the normal suite runs over
# the target's regression corpus (tests/data/fuzz-regressions/<target>/) and its seed files.
file(GLOB zt_cli_commands ${ZUMOTWIN_SOURCE_ROOT}/src/cli/*_command.cpp
     ${ZUMOTWIN_SOURCE_ROOT}/src/cli/world_options.cpp)

set(zt_fuzz_targets world experiment shape skirt signature urdf png cli)
set(world_libs zt_description)
set(experiment_libs zt_description)
set(shape_libs zt_description)
set(skirt_libs zt_description zt_skirt)
set(signature_libs zt_description)
set(urdf_libs zt_description)
set(png_libs zt_description)
# The subcommands' sources compiled once more, for the cli target and its replay (zumotwin itself
# compiles them into its executable).
add_library(zt_fuzz_cli_commands STATIC ${zt_cli_commands})
target_include_directories(zt_fuzz_cli_commands PUBLIC ${ZUMOTWIN_SOURCE_ROOT}/src)
target_link_libraries(zt_fuzz_cli_commands PUBLIC zt_tools zt_experiment zt_sim zt_sensors
                                                  zt_sensors_rendered zt_render
                                                  zt_vision zt_description zt_skirt zt_core CLI11::CLI11)
set(cli_libs zt_fuzz_cli_commands)

# Seed files by target, relative to the source root; scripts/fuzz.sh copies them into the corpus
# and the replay test reads them as they are.
set(world_seeds worlds/line.yaml worlds/lshape.yaml worlds/stress_16x100.yaml worlds/calibration
    worlds/skirt/clearance.yaml worlds/skirt/corner.yaml worlds/skirt/wedge.yaml
    tests/data/description/worlds)
# Not masks.yaml nor masks-cross.yaml: the loader loads the base world once per grid value (128
# and 127 times), 12 s in a release build and over a minute under ASan, so libFuzzer reports them
# as hangs (a known slowness, listed in fuzz/README.md).
set(experiment_seeds worlds/experiments/robots.yaml worlds/experiments/lshape.yaml
    worlds/experiments/perturbation.yaml worlds/experiments/hardware.yaml)
set(shape_seeds worlds/fields/line/shape.yaml worlds/fields/L/shape.yaml
    worlds/fields/ring/shape.yaml worlds/fields/square/shape.yaml)
set(skirt_seeds worlds/skirt/skirts)
set(signature_seeds worlds/pixy/signatures.json)
set(urdf_seeds urdf tests/data/description/urdf)
set(png_seeds worlds/fields/line/field.png tests/golden/overhead_80x50.png)
set(cli_seeds fuzz/seeds/cli)

foreach(t ${zt_fuzz_targets})
  if(ZUMOTWIN_FUZZ)
    add_executable(${t}_fuzz ${t}_fuzz.cpp)
    target_link_libraries(${t}_fuzz PRIVATE ${${t}_libs})
    target_link_options(${t}_fuzz PRIVATE -fsanitize=fuzzer)
    target_include_directories(${t}_fuzz PRIVATE ${ZUMOTWIN_SOURCE_ROOT}/src)
    set_target_properties(${t}_fuzz PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)
  endif()
  if(ZUMOTWIN_TESTS)
    add_executable(${t}_replay ${t}_fuzz.cpp replay_main.cpp)
    target_link_libraries(${t}_replay PRIVATE ${${t}_libs})
    target_include_directories(${t}_replay PRIVATE ${ZUMOTWIN_SOURCE_ROOT}/src)
    set(inputs ${ZUMOTWIN_SOURCE_ROOT}/tests/data/fuzz-regressions/${t})
    foreach(s ${${t}_seeds})
      list(APPEND inputs ${ZUMOTWIN_SOURCE_ROOT}/${s})
    endforeach()
    add_test(NAME FuzzRegression.${t}KeepsTheErrorContract COMMAND ${t}_replay ${inputs}
             WORKING_DIRECTORY ${ZUMOTWIN_SOURCE_ROOT})
    set_tests_properties(FuzzRegression.${t}KeepsTheErrorContract PROPERTIES LABELS fuzz)
  endif()
endforeach()

# Seed lists for scripts/fuzz.sh: one line "<target> <path>" per seed.
set(seed_lines "")
foreach(t ${zt_fuzz_targets})
  foreach(s ${${t}_seeds})
    string(APPEND seed_lines "${t} ${s}\n")
  endforeach()
endforeach()
file(WRITE ${CMAKE_BINARY_DIR}/fuzz-seeds.txt "${seed_lines}")
