#!/usr/bin/env bash
# Install every Debian 12 package stereovp needs, then configure and build Release into build/.
# (dpkg-dev and file: cpack -G DEB computes the package's dependencies with dpkg-shlibdeps; clang-14 and
# libFuzzer: the fuzz targets of tests/fuzz, built by scripts/test_sanitizers.sh.)
# Idempotent: when everything is installed it only runs the (ccache-backed) incremental build.
set -euo pipefail
cd "$(dirname "$0")/.."

PACKAGES=(
  cmake ninja-build g++ ccache pkg-config git python3 python3-venv bc time
  libsystemc-dev verilator yosys
  libopencv-dev libgtest-dev libcli11-dev nlohmann-json3-dev
  python3-matplotlib munge slurm-wlm
  zlib1g-dev
  dpkg-dev file
  clang-14 libfuzzer-14-dev libclang-rt-14-dev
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

# The register map's generator tools (scripts/regmap/generate.sh and the regmap tests), pinned, in
# the project's virtual environment .venv/. The build itself uses the committed generated files.
# vcdvcd: the VCD reader of the trace tests (tests/trace/check_vcd.py).
REGMAP_TOOLS=(systemrdl-compiler==1.33.0 peakrdl-cheader==1.1.0 peakrdl-markdown==1.0.3 peakrdl-ipxact==3.5.0
  peakrdl-html==2.12.2 vcdvcd==2.6.0)
if ! .venv/bin/python - "${REGMAP_TOOLS[@]}" 2>/dev/null <<'EOF'
import sys
from importlib.metadata import version
sys.exit(any(version(n) != v for n, v in (a.split("==") for a in sys.argv[1:])))
EOF
then
  echo "setup: installing ${REGMAP_TOOLS[*]} into .venv" >&2
  [ -x .venv/bin/python ] || python3 -m venv .venv
  .venv/bin/python -m pip install -q --disable-pip-version-check "${REGMAP_TOOLS[@]}"
fi

export CCACHE_DIR="${CCACHE_DIR:-$HOME/.cache/ccache}"
# Clones in other folders (CI) still hit the cache: paths are hashed relative to the checkout.
export CCACHE_BASEDIR="${CCACHE_BASEDIR:-$(pwd)}"
cmake --preset release >/dev/null
cmake --build --preset release
echo "setup: built $(pwd)/build/bin/stereovp" >&2
