# Tests mirror the source folders. One Catch2 executable; ctest runs each TEST_CASE on its own.
find_package(Catch2 REQUIRED)
include(Catch)

add_executable(edi_tests
  main.cpp
  support/test_world.cpp
  support/fuzzylite_bridge.cpp
  core/geometry_test.cpp
  core/mind_event_test.cpp
  core/mind_registry_test.cpp
  behaviors/anchoring_test.cpp
  behaviors/blending_test.cpp
  behaviors/features_test.cpp
  behaviors/fuzzy_behaviors_test.cpp
  behaviors/cross_test.cpp
  behaviors/doorway_situations_test.cpp
  behaviors/fuzzy_mind_test.cpp
  behaviors/fuzzy_localizer_test.cpp
  behaviors/executive_test.cpp
  behaviors/fetch_sequencer_test.cpp
  behaviors/stall_escape_test.cpp
  behaviors/velocity_layer_test.cpp
  behaviors/defuzzify_test.cpp
  behaviors/formula_test.cpp
  behaviors/fuzzy_set_test.cpp
  behaviors/fuzzylite_oracle_test.cpp
  behaviors/jump_gate_test.cpp
  behaviors/reactive_wanderer_test.cpp
  behaviors/localization_test.cpp
  behaviors/localization_levels_test.cpp
  behaviors/path_grid_test.cpp
  behaviors/planner_test.cpp
  behaviors/plan_levels_test.cpp
  behaviors/rule_parser_test.cpp
  behaviors/topology_test.cpp
  engine/cup_test.cpp
  engine/atomic_file_test.cpp
  engine/batch_test.cpp
  engine/determinism_test.cpp
  engine/golden_test.cpp
  engine/disturbances_test.cpp
  engine/doors_test.cpp
  engine/drive_test.cpp
  engine/ecs_test.cpp
  engine/episode_test.cpp
  engine/level_loader_test.cpp
  engine/level_transform_test.cpp
  engine/generator_test.cpp
  engine/people_test.cpp
  engine/prior_map_test.cpp
  engine/rng_test.cpp
  engine/sonar_test.cpp
  engine/world_test.cpp
  render/png_test.cpp
  render/recording_test.cpp
  render/scene_test.cpp
  cli/cli_test.cpp
)
# (behaviors/src: the tests build single behaviors, behaviors/follow.hpp and the like.)
target_include_directories(edi_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/behaviors/src)
target_compile_definitions(edi_tests PRIVATE
  EDI_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  EDI_BINARY="$<TARGET_FILE:edi>")
# fuzzylite is GPL: it is linked into tests and benchmarks only, never into edi.
pkg_check_modules(FUZZYLITE REQUIRED IMPORTED_TARGET fuzzylite)
# The engine tests look into its Box2D world (sonar, timers): the one place outside engine/.
target_link_libraries(edi_tests PRIVATE edi_engine edi_behaviors edi_render box2d::box2d Catch2::Catch2 PkgConfig::FUZZYLITE)
add_dependencies(edi_tests edi)
edi_target_warnings(edi_tests)
catch_discover_tests(edi_tests
  EXTRA_ARGS --warn NoTests
  PROPERTIES TIMEOUT 300)

if(EDI_BENCH)
  find_package(benchmark REQUIRED)
  add_executable(edi_bench bench/bench_main.cpp bench/engine_bench.cpp bench/fuzzy_bench.cpp bench/render_bench.cpp bench/scale_bench.cpp support/scale_level.cpp support/test_world.cpp support/fuzzylite_bridge.cpp)
  target_include_directories(edi_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/behaviors/src)
  target_compile_definitions(edi_bench PRIVATE EDI_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_libraries(edi_bench PRIVATE edi_engine edi_behaviors edi_render box2d::box2d benchmark::benchmark PkgConfig::FUZZYLITE)
  edi_target_warnings(edi_bench)
  # The scaling curves, as a table and a PNG (make bench).
  add_executable(edi_scale bench/scale_plot.cpp support/scale_level.cpp)
  target_include_directories(edi_scale PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(edi_scale PRIVATE edi_engine edi_behaviors edi_render)
  edi_target_warnings(edi_scale)
  # Soak and reset (make soak): minutes, not a ctest.
  add_executable(edi_soak bench/soak.cpp support/test_world.cpp)
  target_include_directories(edi_soak PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(edi_soak PRIVATE EDI_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_libraries(edi_soak PRIVATE edi_engine edi_behaviors)
  edi_target_warnings(edi_soak)
  # Edi and Enki side by side (make bench). Enki is GPL, like fuzzylite: linked here only.
  # (Enki's own enkiConfig.cmake also looks for Qt for its viewer: found here directly.)
  find_path(ENKI_INCLUDE_DIR enki/PhysicalEngine.h)
  find_library(ENKI_LIBRARY enki)
  if(ENKI_INCLUDE_DIR AND ENKI_LIBRARY)
    add_executable(edi_vs_enki bench/enki_side_by_side.cpp)
    target_include_directories(edi_vs_enki SYSTEM PRIVATE ${ENKI_INCLUDE_DIR})
    target_link_libraries(edi_vs_enki PRIVATE edi_engine edi_behaviors box2d::box2d ${ENKI_LIBRARY})
    edi_target_warnings(edi_vs_enki)
    # Both simulators' robots must wander (a few seconds, 2 and 10 robots).
    add_test(NAME bench.edi_vs_enki_robots_move COMMAND edi_vs_enki --robots 2,10 --seconds 10 --check)
  else()
    message(STATUS "Enki (libenki-dev) not found: edi_vs_enki is not built")
  endif()
endif()

# `import edi` (python/): Python's unittest, one ctest per TestCase class, against the
# module in build/python and the edi binary.
if(EDI_PYTHON)
  foreach(suite TestLevel TestBatch TestEnv TestPythonMind TestExamples)
    add_test(NAME "python: ${suite} (tests/python/test_edi.py)"
             COMMAND ${Python_EXECUTABLE} -m unittest -v test_edi.${suite}
             WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/python)
    set_tests_properties("python: ${suite} (tests/python/test_edi.py)" PROPERTIES
      ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;EDI_SOURCE_DIR=${PROJECT_SOURCE_DIR};EDI_BINARY=$<TARGET_FILE:edi>;PYTHONDONTWRITEBYTECODE=1"
      TIMEOUT 300)
  endforeach()
endif()

if(NOT Python_EXECUTABLE)
  find_program(Python_EXECUTABLE python3 REQUIRED)
endif()
# episode.html in a real browser: headless Chromium, driven over the DevTools protocol.
add_test(NAME "viewer: episode.html plays in headless Chromium (tests/render/viewer_browser_test.py)"
         COMMAND ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/render/viewer_browser_test.py $<TARGET_FILE:edi>
                 ${PROJECT_SOURCE_DIR}/levels/empty_room.json ${CMAKE_CURRENT_BINARY_DIR}/viewer-browser)
set_tests_properties("viewer: episode.html plays in headless Chromium (tests/render/viewer_browser_test.py)"
                     PROPERTIES TIMEOUT 300 PASS_REGULAR_EXPRESSION "^ok: ")

# The suite's machinery on a sliver of it (make suite runs the whole): two generated floors
# per split and every shipped level in its five orientations, one seed; the report written.
add_test(NAME "suite: tests/suite/suite.py writes its report (two floors a split, one seed)"
         COMMAND ${CMAKE_COMMAND} -E env
                 ${Python_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tests/suite/suite.py --edi $<TARGET_FILE:edi>
                 --out ${CMAKE_CURRENT_BINARY_DIR}/suite-smoke --jobs 2 --train 1..2 --heldout 10001..10002 --seeds 1..1)
set_tests_properties("suite: tests/suite/suite.py writes its report (two floors a split, one seed)" PROPERTIES
  TIMEOUT 600 PASS_REGULAR_EXPRESSION "### invariance")
# A bad seed range is one line (argparse: exit 2) before any episode runs (it had run both
# generated splits, then failed in the invariance part with edi's whole command line).
add_test(NAME "suite: a bad seed range is one line naming the argument, exit 2"
         COMMAND ${Python_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tests/suite/suite.py --edi $<TARGET_FILE:edi>
                 --out ${CMAKE_CURRENT_BINARY_DIR}/suite-bad --seeds 5..2)
set_tests_properties("suite: a bad seed range is one line naming the argument, exit 2" PROPERTIES
  PASS_REGULAR_EXPRESSION "argument --seeds: found '5..2', expected whole seeds")
