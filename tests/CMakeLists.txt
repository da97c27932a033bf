include(GoogleTest)
salsa_tests(test_core_geometry tests/core/geometry salsa_core_geometry)
salsa_tests(test_core_features tests/core/features salsa_core_features)
salsa_tests(test_core_saliency tests/core/saliency salsa_core_saliency)
salsa_tests(test_core_stereo tests/core/stereo salsa_core_stereo)
salsa_tests(test_core_slam tests/core/slam salsa_core_slam)
salsa_tests(test_core_mapping tests/core/mapping salsa_core_mapping)
salsa_tests(test_core_pipeline tests/core/pipeline salsa_core_pipeline)
salsa_tests(test_sim tests/sim salsa_sim SHARDS 2)
salsa_tests(test_sim_apartment tests/sim/apartment salsa_sim_apartment)
salsa_tests(test_harness_metrics tests/harness/metrics salsa_harness_metrics)
salsa_tests(test_harness_io tests/harness/io salsa_harness_io)
salsa_tests(test_harness_figures tests/harness/figures salsa_harness_figures)
salsa_tests(test_harness_stats tests/harness/stats salsa_harness_stats)
salsa_tests(test_harness tests/harness salsa_harness SHARDS 8
  ALONE GenerateValidity.FiftyTrainSeedsLoadAndCheckOut Readme.RunningByHandCommandsExitAsDocumented)

if(SALSA_BUILD_BENCH)
  add_subdirectory(bench)
endif()

# The CLI tests run the real `salsa` binary.
if(TARGET test_harness)
  add_dependencies(test_harness salsa)
endif()

# The HTML pages of a sweep and of a run load in headless Chromium with every
# image present and a non-blank screenshot.
add_test(NAME html_chromium
         COMMAND bash ${CMAKE_SOURCE_DIR}/tests/harness/html_chromium_test.sh $<TARGET_FILE:salsa> ${CMAKE_BINARY_DIR}/html_chromium)
set_tests_properties(html_chromium PROPERTIES LABELS unit TIMEOUT 300 SKIP_RETURN_CODE 77 ENVIRONMENT "CI=1")

# Layering: core/ includes only core/, sim/ only sim/, core/geometry/ and
# assets/recipe/ (tests/layering_test.sh); the negative test shows the check fails
# on a wrong include.
add_test(NAME layering COMMAND bash ${CMAKE_SOURCE_DIR}/tests/layering_test.sh ${CMAKE_SOURCE_DIR})
add_test(NAME layering_negative COMMAND bash ${CMAKE_SOURCE_DIR}/tests/layering_negative_test.sh)
set_tests_properties(layering layering_negative PROPERTIES LABELS unit)

# Formatting: every tracked C++ file as .clang-format leaves it (`make format`).
add_test(NAME format COMMAND bash ${CMAKE_SOURCE_DIR}/tests/format_test.sh ${CMAKE_SOURCE_DIR})
set_tests_properties(format PROPERTIES LABELS unit SKIP_RETURN_CODE 77)

# Accuracy: every shipped scenario is a test that runs `salsa run` and passes on
# exit 0 (every threshold met). Outputs go to build/accuracy/<scenario>/.
# A scenario listed in SALSA_ACCURACY_PENDING does not meet its thresholds yet:
# its test is registered but disabled (ctest prints it as "Not Run (Disabled)"),
# and the open issue says by how much it misses. Remove it from the list the day
# it passes.
# Empty today: every shipped scenario meets its thresholds.
set(SALSA_ACCURACY_PENDING)
file(GLOB_RECURSE salsa_scenarios CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/scenes/*.yaml)
# scenes/sweeps/ holds sweep specs, not scenarios (see the sweep tests below).
list(FILTER salsa_scenarios EXCLUDE REGEX "/scenes/sweeps/")
foreach(scenario ${salsa_scenarios})
  get_filename_component(name ${scenario} NAME_WE)
  get_filename_component(scene_dir ${scenario} DIRECTORY)
  get_filename_component(scene ${scene_dir} NAME)
  add_test(NAME accuracy.${scene}.${name}
           COMMAND salsa run ${scenario} --out ${CMAKE_BINARY_DIR}/accuracy/${scene}/${name})
  set_tests_properties(accuracy.${scene}.${name} PROPERTIES LABELS accuracy TIMEOUT 1200
                       ENVIRONMENT "CI=1")
  if("${scene}/${name}" IN_LIST SALSA_ACCURACY_PENDING)
    set_tests_properties(accuracy.${scene}.${name} PROPERTIES DISABLED TRUE)
  endif()
endforeach()

# Accuracy as a statistic: the default loop over a few seeds (scenes/sweeps/ci_loop.yaml),
# gated on medians and a p90. The folder is removed first: a trial's id does not
# depend on the build, so an old result must not stand in for this build's.
set(salsa_ci_sweep ${CMAKE_BINARY_DIR}/accuracy/sweeps/ci_loop)
add_test(NAME accuracy.sweep.ci_loop
         COMMAND sh -c "rm -rf '${salsa_ci_sweep}' && exec '$<TARGET_FILE:salsa>' sweep '${CMAKE_SOURCE_DIR}/scenes/sweeps/ci_loop.yaml' --out '${salsa_ci_sweep}' -j 2")
set_tests_properties(accuracy.sweep.ci_loop PROPERTIES LABELS accuracy TIMEOUT 1800 PROCESSORS 2 ENVIRONMENT "CI=1")

# Cluster: a private one-node Slurm cluster runs a 4-trial sweep through
# deploy/slurm/sweep.sbatch; summary.json and trials.csv must equal a local run's.
# Needs root, slurm-wlm and munge; skips (77) when not root.
add_test(NAME cluster.slurm_sweep
         COMMAND bash ${CMAKE_SOURCE_DIR}/tests/cluster/slurm_sweep_test.sh $<TARGET_FILE:salsa> ${CMAKE_SOURCE_DIR})
set_tests_properties(cluster.slurm_sweep PROPERTIES LABELS cluster TIMEOUT 300 SKIP_RETURN_CODE 77 PROCESSORS 2)
