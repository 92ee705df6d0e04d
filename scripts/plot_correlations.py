#!/usr/bin/env python3
"""Plots the Step I correlation series C(H(t), H(t+1)) (Eq. 2) of kinematic_estimate reports.

    scripts/plot_correlations.py OUT.png REPORT.json [REPORT.json ...]

Each report becomes one panel: 1 - C on a log scale, the interval starts the estimator cut at
(solid lines) and, for the built-in synthetic input, the ground-truth topology changes (dashed).
Needs matplotlib (Debian: python3-matplotlib).
"""
import json
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main(argv):
    if len(argv) < 3:
        sys.exit(__doc__)
    out, reports = argv[1], argv[2:]
    fig, axes = plt.subplots(len(reports), 1, figsize=(9, 2.6 * len(reports)), squeeze=False)
    for axis, path in zip(axes[:, 0], reports):
        with open(path) as f:
            report = json.load(f)
        drops = [max(1.0 - c, 1e-5) for c in report["correlations"]]
        # Pair t compares frames t and t+1: draw it at t + 0.5, between the two.
        axis.semilogy([t + 0.5 for t in range(len(drops))], drops, ".-", lw=1, label="1 - C(H(t), H(t+1))")
        threshold = report["parameters"]["topology"]["minimum_drop"]
        axis.axhline(threshold, color="gray", lw=0.8, ls=":", label="minimum drop")
        for i, cut in enumerate(report.get("cut_frames", [])):
            axis.axvline(cut, color="tab:red", lw=1.2, label="interval start" if i == 0 else None)
        for i, change in enumerate(report.get("ground_truth_topology_changes", [])):
            axis.axvline(change, color="black", lw=1, ls="--", label="true topology change" if i == 0 else None)
        axis.set_title(report.get("input", path), fontsize=9)
        axis.set_xlim(0, report["frame_count"] - 1)
        axis.set_xlabel("frame")
        axis.legend(fontsize=7, loc="upper right")
    fig.tight_layout()
    fig.savefig(out, dpi=110)


if __name__ == "__main__":
    main(sys.argv)
