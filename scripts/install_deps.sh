#!/usr/bin/env bash
# Installs the Debian packages salsa needs, if any are missing.
# Not root and something missing: names the packages and the command, exits 1.
set -euo pipefail
pkgs=(
  build-essential cmake pkg-config git
  libmujoco-dev
  libopencv-dev libopencv-contrib-dev
  libeigen3-dev
  libegl-dev libgl1-mesa-dri libegl-mesa0 libgl-dev
  libyaml-cpp-dev nlohmann-json3-dev libcli11-dev libfmt-dev libboost-math-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  slurm-wlm munge   # tests/cluster/slurm_sweep_test.sh (a private one-node Slurm cluster)
  chromium fonts-liberation python3   # tests/harness/html_chromium_test.sh
  mate-backgrounds plasma-workspace-wallpapers   # salsa generate: real photographs and artworks for posters
  clang-format   # make format and the format test (.clang-format)
  clang libfuzzer-14-dev   # make sanitize / make fuzz: ASan + UBSan and the libFuzzer targets (tests/fuzz)
)
missing=()
for p in "${pkgs[@]}"; do
  status=$(dpkg-query -W -f='${Status}' "$p" 2>/dev/null || true)
  [[ "$status" == "install ok installed" ]] || missing+=("$p")
done
[[ ${#missing[@]} -eq 0 ]] && exit 0
if [[ $(id -u) -ne 0 ]]; then
  echo "salsa: missing Debian packages: ${missing[*]}" >&2
  echo "install them with: sudo apt-get update && sudo apt-get install -y ${missing[*]}" >&2
  exit 1
fi
echo "salsa: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
apt-get install -y -qq --no-install-recommends "${missing[@]}"
