#!/usr/bin/env bash
# The detector's whole path, small: `talon dataset` makes a tiny set, train_detector.py
# trains a few steps (the loss must fall) and exports ONNX, and trained_model_tests loads and
# runs it through DnnDetector. Exit 77 (CTest's skip) only when /usr/bin/python3 has no torch.
#   train_smoke_test.sh TALON TRAIN_SCRIPT TRAINED_MODEL_TESTS WORK_DIR
set -euo pipefail
talon="$1" train="$2" model_tests="$3" work="$4"
if ! /usr/bin/python3 -c "import torch" 2>/dev/null; then
  echo "SKIP: /usr/bin/python3 cannot import torch (tools/setup installs python3-torch)"
  exit 77
fi
rm -rf "$work"
mkdir -p "$work"
"$talon" dataset --out "$work/ds" --count 24 --seed 5 --size 160x128 2>/dev/null
# One thread, at normal priority: CTest runs it beside whole missions, and a niced PyTorch
# spinning two threads on two busy cores took past CTest's 300 s instead of 12 s.
OMP_NUM_THREADS=1 /usr/bin/python3 "$train" --data "$work/ds" --out "$work/model.onnx" \
  --steps 40 --batch 8 --threads 1 --report "$work/report.json" --require-loss-fall 2>&1 | tail -2
TALON_ONNX_MODEL="$work/model.onnx" TALON_DATASET_DIR="$work/ds" "$model_tests"
# And through the command line, as a user runs it: exit 0, a JSON report.
image="$(ls "$work/ds/images" | head -1)"
"$talon" detect --detector "dnn:$work/model.onnx" --camera 160x128@90 --json \
  "$work/ds/images/$image" > "$work/detect.json"
grep -q '"images"' "$work/detect.json"
