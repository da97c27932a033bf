# salsa_harness: scenario loading, runner, metrics, reports; and the `salsa` CLI.
# harness/metrics: metric formulas (pure, testable); harness/io: file writers.
salsa_module(salsa_harness_metrics harness/metrics salsa_core ${OpenCV_LIBS} Eigen3::Eigen)
salsa_module(salsa_harness_io harness/io salsa_core ${OpenCV_LIBS} Eigen3::Eigen nlohmann_json::nlohmann_json fmt::fmt)
# harness/stats: the statistics of a sweep over trials (pure; Boost.Math for distributions).
salsa_module(salsa_harness_stats harness/stats Boost::headers)
# harness/figures: the PNG figures of a run (map, errors, loop-closure evidence).
salsa_module(salsa_harness_figures harness/figures salsa_core ${OpenCV_LIBS} Eigen3::Eigen)

file(GLOB harness_srcs CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/harness/*.cc)
list(FILTER harness_srcs EXCLUDE REGEX ".*/main\\.cc$")
add_library(salsa_harness STATIC ${harness_srcs})
target_include_directories(salsa_harness PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(salsa_harness PUBLIC
  salsa_core salsa_sim salsa_sim_apartment salsa_harness_metrics salsa_harness_io salsa_harness_figures salsa_harness_stats
  yaml-cpp nlohmann_json::nlohmann_json CLI11::CLI11 fmt::fmt Threads::Threads)
if(TARGET opencv_saliency)
  target_link_libraries(salsa_harness PUBLIC opencv_saliency)
endif()
# Only version.cc sees SALSA_VERSION: a new commit recompiles that one file.
set_source_files_properties(${CMAKE_SOURCE_DIR}/harness/version.cc PROPERTIES
  COMPILE_DEFINITIONS "SALSA_VERSION=\"${SALSA_VERSION}\"")

add_executable(salsa ${CMAKE_SOURCE_DIR}/harness/main.cc)
target_link_libraries(salsa PRIVATE salsa_harness)
