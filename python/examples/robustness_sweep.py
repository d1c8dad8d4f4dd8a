#!/usr/bin/env python3
"""How much damage a turner's chemotaxis survives, from Python.

Loads a shipped turner and the experiment it was evolved under (its origin names it), sweeps one perturbation with
animat.robustness (the assay at each size, several draws per size, as `animat robustness`), and
plots the reach with the signal and blind against the size, each draw a dot and the mean a line.

    PYTHONPATH=build/python python3 python/examples/robustness_sweep.py reach.png \\
        --genome experiments/genomes/chemotactic_seed2.yaml \\
        --sweep perturbation.broken_springs=0,1,2,4 --draws 5

Exit code 77 (skipped) when matplotlib is missing.
"""

import argparse
import pathlib
import sys

try:
    import matplotlib

    matplotlib.use("Agg")  # no display needed
    import matplotlib.pyplot as plt
except ImportError as missing:
    print(f"skipped: {missing.name} is not installed", file=sys.stderr)
    sys.exit(77)

import numpy as np

import animat


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("png", help="the plot to write")
    ap.add_argument("--genome", default="experiments/genomes/chemotactic_seed2.yaml")
    ap.add_argument("--experiment",
                    help="experiment YAML (default: the one the genome's origin names)")
    ap.add_argument("--sweep", default="perturbation.broken_springs=0,1,2,4",
                    help="KEY=V1,V2,... as `animat robustness --sweep` takes it")
    ap.add_argument("--draws", type=int, default=5)
    ap.add_argument("--placements", type=int, default=40)
    ap.add_argument("--check", action="store_true",
                    help="fail unless the first size is the intact body's assay")
    args = ap.parse_args()

    genome = animat.load_genome(args.genome)
    path = args.experiment or pathlib.Path(args.genome).parent / genome.origin["experiment"]
    experiment = animat.load_experiment(path)
    r = animat.robustness(genome, experiment, args.sweep, draws=args.draws,
                          placements=args.placements)
    print(r.table, end="")

    fig, ax = plt.subplots(figsize=(5, 3.5))
    for name, colour in (("reach_signal", "tab:blue"), ("reach_blind", "tab:grey")):
        for level in r.levels:
            ax.plot([level.size] * r.draws, getattr(level, name), ".", color=colour, alpha=0.5)
        means = [np.mean(getattr(level, name)) for level in r.levels]
        ax.plot([level.size for level in r.levels], means, "-", color=colour,
                label=name.replace("_", " "))
    ax.set_xlabel(r.key)
    ax.set_ylabel("placements reached (both sides)")
    ax.set_ylim(-0.05, 1.05)
    ax.legend()
    fig.tight_layout()
    fig.savefig(args.png, dpi=120)
    print(f"wrote {args.png}")

    if args.check:
        intact = animat.assay(genome, experiment, placements=args.placements)
        reach = (intact.left.reach_signal + intact.right.reach_signal) / 2
        if list(r.levels[0].reach_signal) != [reach] * r.draws:
            sys.exit(f"size {r.levels[0].value}: {list(r.levels[0].reach_signal)}, "
                     f"the intact assay {reach}")


if __name__ == "__main__":
    main()
