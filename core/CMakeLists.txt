# salsa_core: pure algorithms on Eigen and OpenCV. No MuJoCo, EGL, YAML, JSON,
# files or printing.
salsa_module(salsa_core_geometry core/geometry Eigen3::Eigen)
salsa_module(salsa_core_features core/features ${OpenCV_LIBS})
salsa_module(salsa_core_saliency core/saliency salsa_core_geometry salsa_core_features ${OpenCV_LIBS} Eigen3::Eigen)
salsa_module(salsa_core_stereo core/stereo salsa_core_geometry salsa_core_features ${OpenCV_LIBS} Eigen3::Eigen)
salsa_module(salsa_core_slam core/slam salsa_core_geometry ${OpenCV_LIBS} Eigen3::Eigen)
salsa_module(salsa_core_mapping core/mapping salsa_core_geometry Eigen3::Eigen)
# The per-frame algorithm: detect, stereo, update (core/pipeline/frame_step.h).
salsa_module(salsa_core_pipeline core/pipeline salsa_core_features salsa_core_saliency salsa_core_stereo salsa_core_slam ${OpenCV_LIBS} Eigen3::Eigen)

add_library(salsa_core INTERFACE)
target_link_libraries(salsa_core INTERFACE
  salsa_core_geometry salsa_core_features salsa_core_saliency salsa_core_stereo salsa_core_slam salsa_core_mapping salsa_core_pipeline)
