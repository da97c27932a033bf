# The ablation ladder of the default loop, as named variants: the filter with
# real association and odometry, with the true association of every
# observation, with noise-free odometry, with both (the error budget); and the
# detector's defaults beside the paper's reading (DetectorOptions::Paper()) and
# every candidate kept (no saliency selection). Noise seeds 1-5 each (30
# trials, about 9 minutes on 2 cores). Training data (a shipped scene), no gates:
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
