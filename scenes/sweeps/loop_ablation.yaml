# The ablation ladder of the default loop, as named variants: the filter with
# real association and odometry, with the true association of every
# observation, with noise-free odometry, with both (the error budget); and the
# detector's defaults beside the paper's reading (DetectorOptions::Paper()),
# every candidate kept (no saliency selection), the candidates selected on the
# uniformity map alone, on the entropy map alone, and on OpenCV's
# SpectralResidual and FineGrained saliency in place of the paper's maps.
# Noise seeds 1-5 each (50 trials, about 16 minutes on 2 cores). Training data
# (a shipped scene), no gates:
#   build/harness/salsa sweep scenes/sweeps/loop_ablation.yaml --out runs/loop-ablation -j 2
scenarios: [../three_rooms/loop.yaml]
seeds: 1-5
variants:
  - {name: real}
  - {name: known_association, set: {oracle.known_association: true}}
  - {name: perfect_odometry, set: {oracle.perfect_odometry: true}}
  - {name: both_oracles, set: {oracle.known_association: true, oracle.perfect_odometry: true}}
  - {name: paper_detector, set: {detector.preset: paper}}
  - {name: all_candidates, set: {detector.min_contrast_ratio: 0, detector.min_saliency: 0}}
  - {name: uniformity_only, set: {detector.saliency_source: uniformity}}
  - {name: entropy_only, set: {detector.saliency_source: entropy}}
  - {name: spectral_residual, set: {detector.saliency_source: spectral_residual}}
  - {name: fine_grained, set: {detector.saliency_source: fine_grained}}
