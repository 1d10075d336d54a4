#!/usr/bin/env bash
# Install every Debian 12 package stereovp needs, then configure and build Release into build/.
# (dpkg-dev and file: cpack -G DEB computes the package's dependencies with dpkg-shlibdeps.)
# Idempotent: when everything is installed it only runs the (ccache-backed) incremental build.
set -euo pipefail
cd "$(dirname "$0")/.."

PACKAGES=(
  cmake ninja-build g++ ccache pkg-config git python3 bc time
  libsystemc-dev verilator yosys
  libopencv-dev libgtest-dev libcli11-dev nlohmann-json3-dev
  dpkg-dev file
)

missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  SUDO=""
  [ "$(id -u)" -eq 0 ] || SUDO="sudo"
  echo "setup: installing ${missing[*]}" >&2
  $SUDO apt-get update -q
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
fi

export CCACHE_DIR="${CCACHE_DIR:-$HOME/.cache/ccache}"
# Clones in other folders (CI) still hit the cache: paths are hashed relative to the checkout.
export CCACHE_BASEDIR="${CCACHE_BASEDIR:-$(pwd)}"
cmake --preset release >/dev/null
cmake --build --preset release
echo "setup: built $(pwd)/build/bin/stereovp" >&2
