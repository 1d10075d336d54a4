#!/usr/bin/env bash
# The project's test command (README.md): static checks of the RTL, then every CTest case.
set -euo pipefail
cd "$(dirname "$0")/.."
[ -d build ] || { echo "test: build/ missing, run scripts/setup.sh first" >&2; exit 2; }
cmake --build --preset release
for check in scripts/checks/*.sh; do
  [ -e "$check" ] || continue
  echo "== $check" >&2
  bash "$check"
done
ctest --preset release -j "$(nproc)" "$@"
