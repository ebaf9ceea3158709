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
  # USD: pip for Pixar's usd-core (below)
  python3-pip
  # sculptkit-farm: Dask distributed (dask scheduler / dask worker commands)
  python3-distributed python3-dask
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
else
  echo "install-deps: installing ${#missing[@]} packages: ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -q
  $SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
fi

# Pixar's usd-core from PyPI (the one package Debian does not have) for the system python3: the
# interpreter the sculptkit module, Blender 3.4 and the CLI's USD helper all run, so each sees pxr
# without a path to wire. pip as root installs into /usr/local/lib/python3.11/dist-packages, apart
# from apt's /usr/lib/python3/dist-packages; usd-core has no dependencies and --no-deps makes sure
# no apt-managed package is replaced.
usd_core_version=26.11
if /usr/bin/python3 -c "import pxr.Usd, sys; sys.exit(pxr.Usd.GetVersion() != (0, 26, 11))" 2>/dev/null; then
  echo "install-deps: usd-core $usd_core_version already installed"
else
  $SUDO /usr/bin/python3 -m pip install -q --break-system-packages --no-deps "usd-core==$usd_core_version"
fi
echo "install-deps: done"
