#!/usr/bin/env bash
# Regenerates every committed view of the register map from platform/regmap.rdl with the project's
# virtual environment (.venv/, made by scripts/setup.sh): see scripts/regmap/generate.py.
#   bash scripts/regmap/generate.sh                     # rewrite the committed files
#   bash scripts/regmap/generate.sh --out DIR           # write them under DIR instead
#   bash scripts/regmap/generate.sh --html DIR          # also the peakrdl-html pages
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
py="${STEREOVP_VENV:-$(cd "$here/../.." && pwd)/.venv}/bin/python"
if [ ! -x "$py" ]; then
  echo "generate.sh: no $py: run scripts/setup.sh (it makes .venv with the pinned PeakRDL tools)" >&2
  exit 1
fi
exec "$py" "$here/generate.py" "$@"
