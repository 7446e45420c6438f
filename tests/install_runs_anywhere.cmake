# Installs the build into a temporary prefix and runs a 10-s default mission from a directory outside
# the checkout and the prefix: the installed scx finds its model, configs and worlds by itself.
# Run by ctest (CMakeLists.txt) as: cmake -DBUILD_DIR=... -DVERSION=... -P install_runs_anywhere.cmake
string(MD5 tag "${BUILD_DIR}")
set(work /tmp/scx-install-test-${tag})
file(REMOVE_RECURSE ${work})
file(MAKE_DIRECTORY ${work}/elsewhere)
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${work}/prefix
                RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
if(rc)
  message(FATAL_ERROR "cmake --install failed (${rc}): ${err}")
endif()
execute_process(COMMAND ${work}/prefix/bin/scx --version OUTPUT_VARIABLE version RESULT_VARIABLE rc)
if(rc OR NOT version MATCHES "scx ${VERSION}")
  message(FATAL_ERROR "scx --version printed '${version}' (exit ${rc}), expected scx ${VERSION}")
endif()
execute_process(COMMAND ${work}/prefix/bin/scx explore
                        --config ${work}/prefix/share/scx/experiments/configs/sc_explorer.yaml
                        --set mission.budget_s=10 --out run
                WORKING_DIRECTORY ${work}/elsewhere RESULT_VARIABLE rc ERROR_VARIABLE err)
if(rc OR NOT EXISTS ${work}/elsewhere/run/metrics.csv)
  message(FATAL_ERROR "the installed scx did not run the default mission from ${work}/elsewhere (${rc}): ${err}")
endif()
file(REMOVE_RECURSE ${work})
