# A back-end tuning sweep over the default loop: the association gate and the
# descriptor ratio, noise seeds 1-3 (12 trials). Every trial shares the loop's
# front end (same images, detector and stereo options), so with a front-end
# cache one trial renders and detects and the others run the back end alone:
#   build/harness/salsa sweep scenes/sweeps/slam_tuning.yaml --out runs/slam-tuning --frontend-cache runs/frontend-cache
# scripts/frontend_cache_speedup.sh runs it with and without the cache and
# prints the per-trial ratio (README "Front-end cache"). Training data (a
# shipped scene), no gates.
scenarios: [../three_rooms/loop.yaml]
seeds: 1-3
grid:
  slam.association_gate_chi2: [9.21, 13.8]
  slam.descriptor_ratio: [0.7, 0.8]
