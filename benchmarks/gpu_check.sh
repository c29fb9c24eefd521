#!/bin/sh
# The CUDA checks and timings (benchmarks/gpu_check.py), in two steps:
#   here, with GDAL:        sh benchmarks/gpu_check.sh prepare
#                           (writes gpu_check_data/tile.npz, git-ignored: give it to the device tool's carry)
#   on the GPU machine:     sh benchmarks/gpu_check.sh run
#                           (CPU and CUDA: the RPC engine on 1e6 points, GCCC, the network and the default
#                           matcher on the tile; gpu_check_data/gpu_check.json, copied to $OUT when set)
# The device image has PyTorch and numpy but neither GDAL nor pyproj: the run step needs only those.
set -e
cd "$(dirname "$0")/.."
PY=${PYTHON:-$( [ -x .venv/bin/python ] && echo .venv/bin/python || echo python3 )}
case "$1" in
  prepare) "$PY" benchmarks/gpu_check.py --prepare gpu_check_data ;;
  run)
    nvidia-smi --query-gpu=name,memory.total,driver_version --format=csv,noheader || echo "no nvidia-smi"
    "$PY" benchmarks/gpu_check.py --run gpu_check_data
    if [ -n "$OUT" ]; then cp gpu_check_data/gpu_check.json "$OUT/"; fi ;;
  *) echo "usage: sh benchmarks/gpu_check.sh prepare|run" >&2; exit 2 ;;
esac
