#!/usr/bin/env bash
# Installs every Debian 12 package sculptkit needs to build, test, GUI-test, fuzz and benchmark.
# Idempotent; run as root (or with sudo available). Fails loudly on any error.
set -euo pipefail

packages=(
  # toolchain
  build-essential cmake ninja-build pkg-config clang libclang-rt-14-dev
  # core libraries
  libeigen3-dev libopenmesh-dev libtinygltf-dev nlohmann-json3-dev libstb-dev libdraco-dev libmeshoptimizer-dev
  libsuitesparse-dev libopenblas0-pthread libopenblas-pthread-dev
  # app
  libglfw3-dev libimgui-dev libglm-dev libgl-dev libgl1-mesa-dri libegl-mesa0
  # tests and benchmarks
  libgtest-dev libgmock-dev libbenchmark-dev
  # GUI tests, Blender round trips, malformed-file corpus
  ccache
  xvfb xauth xdotool x11-utils imagemagick blender python3-numpy assimp-testmodels
  # Python module (for the system python3, the one Blender embeds) and its tests
  pybind11-dev python3-dev python3-pytest
  # the glTF-Validator in the tests runs on node (its npm packages: scripts/install-test-tools.sh)
  nodejs
)

if [ "$(id -u)" -eq 0 ]; then SUDO=""; else SUDO="sudo"; fi

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ "${#missing[@]}" -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages already installed"
  exit 0
fi

echo "install-deps: installing ${#missing[@]} packages: ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -q
$SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
echo "install-deps: done"
