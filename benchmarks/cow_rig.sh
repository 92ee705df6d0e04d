#!/bin/bash
# Accuracy against a real rig: the shared cow (../shared/data/cow-all, a rigged model with 16
# joints) as its rest pose and the poses of poses-2, made into a sequence with its ground truth
# by kinematic_rig, estimated with kinematic_estimate's defaults and scored by kinematic_eval.
#   benchmarks/cow_rig.sh [BUILD_DIR] [WORK_DIR] [extra kinematic_estimate options]
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
build="${1:-$here/build}"
work="${2:-$(mktemp -d)}"
shift $(($# < 2 ? $# : 2))
cow="$here/../shared/data/cow-all"
if [ ! -d "$cow" ]; then
  echo "cow data not found at $cow" >&2
  exit 2
fi
"$build/apps/kinematic_rig" --quiet --skeleton "$cow/cow.tgf" --rest "$cow/cow.obj" \
  --poses "$cow/poses-2" --output "$work/cow"
/usr/bin/time -f "kinematic_estimate: %e s wall, %M KB peak" \
  "$build/apps/kinematic_estimate" --quiet --input "$work/cow" --output "$work/cow.out" "$@"
"$build/apps/kinematic_eval" --estimate "$work/cow.out/skeleton.json" --truth "$work/cow/ground_truth.json"
