# libFuzzer targets (SALSA_FUZZ=ON, clang): `make fuzz` runs each for
# FUZZ_SECONDS on its seed corpus under corpus/<name>/. A crash is saved as
# crash-* in the build folder: add it to the corpus and a unit test.
foreach(target scenario sweep_spec report detector frontend_cache dataset)
  add_executable(fuzz_${target} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_${target}.cc)
  target_compile_options(fuzz_${target} PRIVATE -fsanitize=fuzzer-no-link)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
endforeach()
target_link_libraries(fuzz_scenario PRIVATE salsa_harness)
target_link_libraries(fuzz_sweep_spec PRIVATE salsa_harness)
target_link_libraries(fuzz_report PRIVATE salsa_harness)
target_link_libraries(fuzz_frontend_cache PRIVATE salsa_harness)
target_link_libraries(fuzz_dataset PRIVATE salsa_harness)
target_link_libraries(fuzz_detector PRIVATE salsa_core_saliency ${OpenCV_LIBS})
