cmake_minimum_required(VERSION 3.25)
project(scx VERSION 0.4.0 LANGUAGES CXX C)

# One library target per folder (README, Architecture); the `scx` CLI; one GoogleTest executable
# per test file (run by ctest); one Google Benchmark executable `scx_bench` (built, not run by ctest).

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
  set(CMAKE_C_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(ZLIB REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
find_package(embree 3 REQUIRED)
find_package(assimp REQUIRED)
find_package(octomap REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(spdlog REQUIRED)
find_package(OpenSSL REQUIRED)  # SHA-256 of the model file in summary.json
find_package(fmt REQUIRED)
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
find_package(Threads REQUIRED)
# LibTorch (Debian's, CPU) is used only inside learning/src (each translation unit that includes it costs ~20 s and 1 GB).
find_package(Torch REQUIRED)
find_package(SUNDIALS REQUIRED)
find_package(ompl REQUIRED)      # lowercase in OMPL 1.5.2; no imported target, plain variables
find_package(Ceres REQUIRED)
find_package(fcl REQUIRED)

# Warnings are errors on project code only (dependencies are included as SYSTEM).
set(SCX_WARNINGS -Wall -Wextra -Werror)

# scx_add_library(<folder> [DEPS <targets>...]): target scx_<folder> from <folder>/src/*.cpp with
# public headers in <folder>/include. Sources are globbed so that adding a file needs no edit here.
function(scx_add_library folder)
  cmake_parse_arguments(ARG "" "" "DEPS;PRIVATE_DEPS" ${ARGN})
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/src/*.cpp)
  add_library(scx_${folder} STATIC ${sources})
  target_include_directories(scx_${folder} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/include)
  target_compile_options(scx_${folder} PRIVATE ${SCX_WARNINGS})
  target_link_libraries(scx_${folder} PUBLIC ${ARG_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
endfunction()

# scx_add_tests(<folder> [DEPS <targets>...]): one executable per tests/<folder>/*.cpp.
function(scx_add_tests folder)
  cmake_parse_arguments(ARG "" "" "DEPS" ${ARGN})
  file(GLOB test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/${folder}/*.cpp)
  foreach(src ${test_sources})
    get_filename_component(name ${src} NAME_WE)
    set(target scx_test_${folder}_${name})
    add_executable(${target} ${src})
    target_compile_options(${target} PRIVATE ${SCX_WARNINGS})
    target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/tests)
    target_link_libraries(${target} PRIVATE ${ARG_DEPS} GTest::gtest GTest::gtest_main)
    target_compile_definitions(${target} PRIVATE SCX_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
                                                 SCX_BINARY="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/scx")
    if(TARGET scx)
      add_dependencies(${target} scx)  # tests that run the CLI as a process
    endif()
    gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${folder})
  endforeach()
endfunction()

include(GoogleTest)
enable_testing()

scx_add_library(core DEPS Eigen3::Eigen yaml-cpp PRIVATE_DEPS PkgConfig::STB ZLIB::ZLIB)
# findDataFile (core/data_files.h): a program of this build tree also reads the source tree.
set_source_files_properties(core/src/data_files.cpp PROPERTIES COMPILE_DEFINITIONS
  "SCX_BUILD_RUNTIME_DIR=\"${CMAKE_RUNTIME_OUTPUT_DIRECTORY}\";SCX_BUILD_SOURCE_DIR=\"${CMAKE_CURRENT_SOURCE_DIR}\"")
scx_add_library(sim DEPS scx_core PRIVATE_DEPS embree assimp::assimp fmt::fmt)
scx_add_library(maps DEPS scx_core ${OCTOMAP_LIBRARIES})
target_include_directories(scx_maps SYSTEM PUBLIC ${OCTOMAP_INCLUDE_DIRS})

scx_add_library(dynamics DEPS scx_core PRIVATE_DEPS SUNDIALS::cvode SUNDIALS::nvecserial)
scx_add_library(planners DEPS scx_core scx_maps scx_dynamics ${OMPL_LIBRARIES} Ceres::ceres)
target_include_directories(scx_planners SYSTEM PUBLIC ${OMPL_INCLUDE_DIRS})
scx_add_library(learning DEPS scx_core scx_maps scx_sim PRIVATE_DEPS ZLIB::ZLIB ${TORCH_LIBRARIES})

scx_add_tests(core DEPS scx_core)
scx_add_tests(sim DEPS scx_sim)
scx_add_tests(maps DEPS scx_maps scx_sim)
scx_add_tests(learning DEPS scx_learning)
scx_add_tests(dynamics DEPS scx_dynamics)
scx_add_tests(planners DEPS scx_planners scx_sim)

# experiments/ in libraries by layer (each experiments/<layer>/{include,src}); the arrows are the only
# dependencies: common (run folders, child processes, logs, YAML/JSON, plots, metrics.csv and the
# series figures) <- mission (scenario, mission loop, metrics, outputs, viewer recording; the
# robotics libraries) and <- analysis (run results, statistics, reports, figures) <- batch (sweeps,
# Slurm, shard locks, status; no robotics library) <- cli (the `scx` commands, over all of them).
function(scx_add_experiments_layer layer)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/experiments/${layer}/src/*.cpp)
  add_library(scx_experiments_${layer} STATIC ${sources})
  target_include_directories(scx_experiments_${layer} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/experiments/${layer}/include)
  target_compile_options(scx_experiments_${layer} PRIVATE ${SCX_WARNINGS})
  target_link_libraries(scx_experiments_${layer} PUBLIC ${ARGN})
endfunction()
scx_add_experiments_layer(common scx_core nlohmann_json::nlohmann_json spdlog::spdlog fmt::fmt Threads::Threads
  OpenSSL::Crypto)
scx_add_experiments_layer(mission scx_experiments_common scx_sim scx_maps scx_learning scx_dynamics scx_planners fcl
  ZLIB::ZLIB)
scx_add_experiments_layer(analysis scx_experiments_common)
scx_add_experiments_layer(batch scx_experiments_analysis)
scx_add_experiments_layer(cli scx_experiments_mission scx_experiments_batch CLI11::CLI11)
# Every layer, for the tests, the benchmarks and the fuzz targets.
add_library(scx_experiments INTERFACE)
target_link_libraries(scx_experiments INTERFACE scx_experiments_cli)

# The version and git commit `scx --version` and summary.json report (build_info.h): regenerated at
# every build, rewritten only when the commit changes, and linked into `scx` alone.
set(build_info_source ${CMAKE_BINARY_DIR}/generated/build_info.cpp)
add_custom_target(scx_build_info
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR} -DVERSION=${PROJECT_VERSION}
          -DOUT=${build_info_source} -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/build_info.cmake
  BYPRODUCTS ${build_info_source})
add_executable(scx experiments/app/main.cpp ${build_info_source})
add_dependencies(scx scx_build_info)
target_compile_options(scx PRIVATE ${SCX_WARNINGS})
target_link_libraries(scx PRIVATE scx_experiments_cli)

file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/experiments/bench/*.cpp)
if(bench_sources)
  add_executable(scx_bench ${bench_sources})
  target_compile_options(scx_bench PRIVATE ${SCX_WARNINGS})
  target_link_libraries(scx_bench PRIVATE scx_experiments benchmark::benchmark benchmark::benchmark_main)
endif()

scx_add_tests(experiments DEPS scx_experiments)
# `scx sweep --slurm` end to end on a single-node Slurm that the test starts and stops itself.
add_test(NAME slurm_sweep COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/experiments/slurm_sweep.sh $<TARGET_FILE:scx>)
set_tests_properties(slurm_sweep PROPERTIES TIMEOUT 180 LABELS experiments)

# notebooks_cpp/: one literate study per question of Sec. VI, each an executable notebook_<study>
# (notebook.h); each has a smoke test that runs its sweep's first world and seed and writes its report.
add_library(scx_notebook STATIC notebooks_cpp/notebook.cpp notebooks_cpp/claim.cpp)
target_include_directories(scx_notebook PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/notebooks_cpp)
target_compile_options(scx_notebook PRIVATE ${SCX_WARNINGS})
# The notebooks run sweeps and read their results (and one replans on recorded maps): not the CLI.
target_link_libraries(scx_notebook PUBLIC scx_experiments_batch scx_experiments_mission)
scx_add_tests(notebooks DEPS scx_notebook)
file(GLOB notebook_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/notebooks_cpp/*.cpp)
list(FILTER notebook_sources EXCLUDE REGEX "/(notebook|claim)\\.cpp$")
foreach(src ${notebook_sources})
  get_filename_component(study ${src} NAME_WE)
  add_executable(notebook_${study} ${src})
  target_compile_options(notebook_${study} PRIVATE ${SCX_WARNINGS})
  target_link_libraries(notebook_${study} PRIVATE scx_notebook)
  add_dependencies(notebook_${study} scx)
  set(dir ${CMAKE_CURRENT_BINARY_DIR}/notebooks/${study})
  # A fresh sweep every time: a resumed one would skip its runs and test nothing new.
  add_test(NAME notebook_${study}_clean COMMAND ${CMAKE_COMMAND} -E rm -rf ${dir})
  add_test(NAME notebook_${study}_smoke
           COMMAND notebook_${study} --run --smoke --jobs 2 --in ${dir}/sweep --out ${dir}/report
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(notebook_${study}_clean PROPERTIES FIXTURES_SETUP notebook_${study} LABELS notebooks)
  set_tests_properties(notebook_${study}_smoke PROPERTIES FIXTURES_REQUIRED notebook_${study} LABELS notebooks)
endforeach()

# Installation: the programs in <prefix>/bin, the files scx ships under <prefix>/share/scx at their
# repository paths (core/data_files.h finds them there from any working directory).
install(TARGETS scx RUNTIME DESTINATION bin)
foreach(study ${notebook_sources})
  get_filename_component(study ${study} NAME_WE)
  install(TARGETS notebook_${study} RUNTIME DESTINATION bin)
endforeach()
install(FILES learning/models/scx_sc_net.scxnet DESTINATION share/scx/learning/models)
install(DIRECTORY experiments/configs experiments/sweeps experiments/worlds DESTINATION share/scx/experiments)
# Every command of the README's CLI tour, as written (missions and sweeps shortened): tests/readme_tour.sh.
add_test(NAME readme_tour COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/readme_tour.sh ${CMAKE_BINARY_DIR}/bin)
set_tests_properties(readme_tour PROPERTIES TIMEOUT 900 LABELS experiments)
# An installation into a temporary prefix runs a short default mission from another directory.
add_test(NAME install_runs_anywhere
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR} -DVERSION=${PROJECT_VERSION}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/tests/install_runs_anywhere.cmake)
set_tests_properties(install_runs_anywhere PROPERTIES LABELS experiments)
# docs/equations.md states every equation label the code cites.
add_test(NAME equations_documented
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/tests/equations_documented.cmake)
set_tests_properties(equations_documented PROPERTIES LABELS core)
add_test(NAME shared_defaults_once
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/tests/shared_defaults_once.cmake)
set_tests_properties(shared_defaults_once PROPERTIES LABELS core)
add_test(NAME code_formatted
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/tests/code_formatted.cmake)
set_tests_properties(code_formatted PROPERTIES LABELS core)

# viewer/: the browser viewer of runs (three.js), bundled by vite from the committed package-lock.json
# (`npm ci`; no internet at run time) into share/scx/viewer, beside bin/ in the build tree and in an
# installed tree alike, where `scx view` finds it. Tests: the page's unit tests (node's test runner)
# and a browser test of `scx view` on short missions in headless Chromium (viewer/browser_test/).
# The viewer is optional: without node >= 20.19 (vite 8) and npm, the C++ build and its tests go on
# and `scx view` says the bundle is missing.
find_program(NODE_PROGRAM node)
find_program(NPM_PROGRAM npm)
set(viewer_missing "")
if(NOT NODE_PROGRAM OR NOT NPM_PROGRAM)
  set(viewer_missing "node and npm not found")
else()
  execute_process(COMMAND ${NODE_PROGRAM} -p "process.versions.node" OUTPUT_VARIABLE node_version
                  OUTPUT_STRIP_TRAILING_WHITESPACE)
  if(node_version VERSION_LESS 20.19)
    set(viewer_missing "${NODE_PROGRAM} is node ${node_version}; its bundler (vite 8) needs >= 20.19")
  endif()
endif()
if(viewer_missing)
  message(STATUS "viewer/: not built (${viewer_missing}); `scx view` needs it, the rest of scx does not")
else()
  set(viewer_dir ${CMAKE_CURRENT_SOURCE_DIR}/viewer)
  set(viewer_bundle ${CMAKE_BINARY_DIR}/share/scx/viewer)
  file(GLOB viewer_sources CONFIGURE_DEPENDS ${viewer_dir}/src/* ${viewer_dir}/index.html ${viewer_dir}/vite.config.js)
  add_custom_command(OUTPUT ${viewer_dir}/node_modules/.package-lock.json
    COMMAND ${NPM_PROGRAM} ci --no-audit --no-fund --loglevel=error
    DEPENDS ${viewer_dir}/package.json ${viewer_dir}/package-lock.json
    WORKING_DIRECTORY ${viewer_dir} COMMENT "viewer: npm ci")
  add_custom_command(OUTPUT ${viewer_bundle}/index.html
    COMMAND ${NPM_PROGRAM} exec --offline -- vite build --logLevel warn --outDir ${viewer_bundle} --emptyOutDir
    DEPENDS ${viewer_dir}/node_modules/.package-lock.json ${viewer_sources}
    WORKING_DIRECTORY ${viewer_dir} COMMENT "viewer: vite build")
  add_custom_target(scx_viewer ALL DEPENDS ${viewer_bundle}/index.html)
  install(DIRECTORY ${viewer_bundle}/ DESTINATION share/scx/viewer)
  add_test(NAME viewer_unit COMMAND ${NODE_PROGRAM} --test test/ WORKING_DIRECTORY ${viewer_dir})
  add_test(NAME viewer_browser
    COMMAND ${NODE_PROGRAM} ${viewer_dir}/browser_test/view_missions.mjs $<TARGET_FILE:scx> ${CMAKE_BINARY_DIR}/viewer_test
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(viewer_unit viewer_browser PROPERTIES LABELS viewer)
endif()
# Hardening. `cmake --preset asan` (CMakePresets.json) builds everything with clang,
# AddressSanitizer and UndefinedBehaviorSanitizer, and with SCX_FUZZ the libFuzzer targets.
# Target `sanitizer_tests`: the test suites that do not link LibTorch (scripts/test.sh runs them).
# Target `fuzz_targets`: one executable fuzz_<reader> per tests/fuzz/fuzz_<reader>.cpp, run by
# scripts/fuzz.sh with its seed corpus tests/fuzz/corpus/<reader>/.
get_property(scx_all_targets DIRECTORY PROPERTY BUILDSYSTEM_TARGETS)
# The folders are those of scripts/test.sh's `ctest -L` (a test carries its folder as its label).
set(scx_torch_free_tests ${scx_all_targets})
list(FILTER scx_torch_free_tests INCLUDE REGEX "^scx_test_(core|sim|maps|dynamics|planners)_")
add_custom_target(sanitizer_tests DEPENDS ${scx_torch_free_tests})

option(SCX_FUZZ "build the libFuzzer targets of tests/fuzz (clang only)" OFF)
if(SCX_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "SCX_FUZZ needs clang (libFuzzer): configure with `cmake --preset asan`")
  endif()
  # The model and recording readers are built from their own sources: scx_learning links LibTorch.
  set(fuzz_sources_model_file learning/src/model_file.cpp)
  set(fuzz_deps_model_file scx_core)
  set(fuzz_sources_recording learning/src/recording.cpp learning/src/zlib_blob.cpp)
  set(fuzz_deps_recording scx_sim ZLIB::ZLIB)
  set(fuzz_deps_pcd scx_sim)
  set(fuzz_deps_mesh scx_sim)
  set(fuzz_deps_world_yaml scx_sim)
  set(fuzz_deps_map_file scx_maps)
  set(fuzz_deps_scenario scx_experiments_mission)
  file(GLOB fuzz_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/fuzz/fuzz_*.cpp)
  add_custom_target(fuzz_targets)
  foreach(src ${fuzz_sources})
    get_filename_component(target ${src} NAME_WE)
    string(REGEX REPLACE "^fuzz_" "" reader ${target})
    if(NOT DEFINED fuzz_deps_${reader})
      message(FATAL_ERROR "tests/fuzz/${target}.cpp: name its libraries as fuzz_deps_${reader} in CMakeLists.txt")
    endif()
    add_executable(${target} ${src} ${fuzz_sources_${reader}})
    target_compile_options(${target} PRIVATE ${SCX_WARNINGS})
    target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/tests/fuzz
                                                 ${CMAKE_CURRENT_SOURCE_DIR}/learning/include
                                                 ${CMAKE_CURRENT_SOURCE_DIR}/learning/src)
    target_link_libraries(${target} PRIVATE ${fuzz_deps_${reader}})
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
    add_dependencies(fuzz_targets ${target})
  endforeach()
endif()
