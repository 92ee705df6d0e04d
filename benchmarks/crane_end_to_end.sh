#!/bin/bash
# The whole kinematic_estimate (Steps I-III) on the 175-frame crane capture (10,002 vertices),
# timed: issue 6's speed bar is 60 s on the project's 2-core machine.
#   benchmarks/crane_end_to_end.sh [BUILD_DIR] [DATA_DIR]
# Prints the wall seconds, the per-stage seconds of report.json and the skeleton's size.
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
build="${1:-$here/build}"
data="${2:-$here/../shared/data/crane}"
if [ ! -d "$data" ]; then
  echo "crane data not found at $data (pass DATA_DIR)" >&2
  exit 2
fi
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
start=$(date +%s.%N)
"$build/apps/kinematic_estimate" --input "$data" --output "$out" --quiet
end=$(date +%s.%N)
echo "crane: $(echo "$end - $start" | bc) s wall"
/usr/bin/env python3 - "$out/report.json" <<'PY'
import json, sys
report = json.load(open(sys.argv[1]))
print("stages:", ", ".join(f"{k} {v:.2f} s" for k, v in report["timings"].items()))
s = report["skeleton"]
print(f"skeleton: {s['joints']} joints ({s['tips']} tips), {s['bones']} bones, {s['inferred_positions']} inferred positions")
PY
