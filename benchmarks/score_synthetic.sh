#!/bin/bash
# End-to-end accuracy on generated sequences: kinematic_synth -> kinematic_estimate (defaults,
# plus any extra options given) -> kinematic_eval, for seven kinds of sequence and seven seeds,
# then the mean of each kind's figures (doc/kinematics.md's table).
#   benchmarks/score_synthetic.sh [BUILD_DIR] [WORK_DIR] [-- extra kinematic_estimate options]
# SEEDS="601 602" and KINDS="human40 octopus40" choose other seeds (the held-out ones are
# 601-607) or fewer kinds.
# About 15 minutes on a 2-core machine. WORK_DIR keeps the sequences, so a second run only
# estimates again.
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
build="$here/build"
work="$(mktemp -d)"
if [ $# -gt 0 ] && [ "$1" != "--" ]; then build="$1"; shift; fi
if [ $# -gt 0 ] && [ "$1" != "--" ]; then work="$1"; shift; fi
if [ $# -gt 0 ] && [ "$1" = "--" ]; then shift; fi
mkdir -p "$work"
declare -A kinds=(
  [human40]="--preset human --frames 40"
  [human60]="--preset human --frames 60"
  [human60_noise]="--preset human --frames 60 --noise 0.005"
  [human60_contact]="--preset human --frames 60 --contact"
  [human40_contact]="--preset human --frames 40 --contact"
  [quadruped40]="--preset quadruped --frames 40"
  [octopus40]="--preset octopus --frames 40"
)
results="$work/results.txt"
: > "$results"
for kind in ${KINDS:-human40 human60 human60_noise human60_contact human40_contact quadruped40 octopus40}; do
  [ -n "${kinds[$kind]:-}" ] || { echo "unknown kind '$kind' (known: ${!kinds[*]})" >&2; exit 2; }
  for seed in ${SEEDS:-501 502 503 504 505 506 507}; do
    sequence="$work/$kind-$seed"
    [ -f "$sequence/ground_truth.json" ] ||
      "$build/apps/kinematic_synth" --quiet ${kinds[$kind]} --seed "$seed" --output "$sequence" > /dev/null
    start=$(date +%s.%N)
    "$build/apps/kinematic_estimate" --quiet --input "$sequence" --output "$sequence.out" "$@"
    seconds=$(echo "$(date +%s.%N) - $start" | bc)
    score=$("$build/apps/kinematic_eval" --estimate "$sequence.out/skeleton.json" \
      --truth "$sequence/ground_truth.json" --json | tr -d '\n ')
    echo "$kind $seed $seconds $score" >> "$results"
  done
done
/usr/bin/env python3 - "$results" <<'PY'
import json, sys
from collections import defaultdict
rows = defaultdict(list)
for line in open(sys.argv[1]):
    kind, seed, seconds, score = line.split(maxsplit=3)
    d = json.loads(score)
    # A run with no matched joint has no error: count it as the matching radius, 5%.
    rows[kind].append((d["joint_error_mean"] or 5.0, d["joint_error_max"] or 5.0, d["recall"],
                       d["precision"], d["bone_length_cv"], float(seconds)))
print("| sequence | runs | joint error mean / max | recall | precision | bone_length_cv | s |")
print("|---|---|---|---|---|---|---|")
for kind, values in rows.items():
    n = len(values)
    m = [sum(v[i] for v in values) / n for i in range(6)]
    cv = max(v[4] for v in values)
    print(f"| {kind} | {n} | {m[0]:.2f} / {m[1]:.2f} | {m[2]:.2f} | {m[3]:.2f} | <= {cv:.1g} | {m[5]:.1f} |")
PY
