#!/usr/bin/env bash
# Static check of the async FIFO RTL: Verilator lint with every warning enabled must be clean,
# for the thesis' geometry and for a small one.
set -euo pipefail
cd "$(dirname "$0")/../.."
src=(rtl/fifo/async_fifo.v rtl/fifo/fifomem.v rtl/fifo/sync_r2w.v rtl/fifo/sync_w2r.v
     rtl/fifo/rptr_empty.v rtl/fifo/wptr_full.v)
for params in "-GDSIZE=32 -GASIZE=5" "-GDSIZE=8 -GASIZE=2" "-GDSIZE=16 -GASIZE=9"; do
  # shellcheck disable=SC2086
  verilator --lint-only -Wall --top-module async_fifo $params "${src[@]}"
done
echo "lint_fifo: clean"
