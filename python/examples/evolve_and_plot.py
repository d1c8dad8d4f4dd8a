#!/usr/bin/env python3
"""A short evolution by build/animat, then its champion from Python.

Runs `animat evolve` on the embedded default experiment for a few generations on one thread
into a run directory, reads the run's generations.csv with pandas, loads its champion.yaml and
experiment.yaml with the animat module, replays the champion and plots the centre of mass of
each phase to a PNG.

    PYTHONPATH=build/python python3 python/examples/evolve_and_plot.py trajectories.png

Exit code 77 (skipped) when matplotlib or pandas is missing.
"""

import argparse
import pathlib
import shutil
import subprocess
import sys
import tempfile

try:
    import matplotlib

    matplotlib.use("Agg")  # no display needed
    import matplotlib.pyplot as plt
    import pandas
except ImportError as missing:
    print(f"skipped: {missing.name} is not installed", file=sys.stderr)
    sys.exit(77)

import animat


def default_binary():
    """build/animat above the package's folder (build/python/animat), else animat on PATH."""
    beside = pathlib.Path(animat.__file__).resolve().parents[2] / "animat"
    return str(beside) if beside.is_file() else shutil.which("animat")


def evolve(binary, run_dir, generations):
    subprocess.run(
        [binary, "evolve", "--out", str(run_dir), "--generations", str(generations),
         "--threads", "1"],
        check=True)


def plot(replay, title, png):
    """Left: every phase with its food particle; right: the paths alone, closer."""
    fig, (whole, paths) = plt.subplots(1, 2, figsize=(11, 5.5))
    for phase in replay.phases:
        com = phase.centre_of_mass
        for ax in (whole, paths):
            (line,) = ax.plot(com[:, 0], com[:, 1], label=phase.name, linewidth=1)
        if phase.food is not None:
            whole.plot(*phase.food, "o", color=line.get_color(), markersize=6)
    for ax in (whole, paths):
        ax.set_aspect("equal", adjustable="datalim")
        ax.set_xlabel("x (u)")
        ax.set_ylabel("y (u)")
    whole.set_title("centre of mass and food")
    paths.set_title("centre of mass")
    paths.legend(fontsize="small")
    fig.suptitle(title)
    pathlib.Path(png).parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(png, dpi=100)
    plt.close(fig)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("png", help="the picture to write")
    parser.add_argument("--animat", default=default_binary(), help="the animat program")
    parser.add_argument("--generations", type=int, default=5)
    parser.add_argument("--run-dir",
                        help="keep the run in this new folder (default: a temporary one)")
    args = parser.parse_args()
    if not args.animat:
        parser.error("animat program not found: give --animat")

    with tempfile.TemporaryDirectory() as tmp:
        run_dir = pathlib.Path(args.run_dir or pathlib.Path(tmp) / "run")
        evolve(args.animat, run_dir, args.generations)

        # CSV files may begin with a comment line (#) naming what made them.
        generations = pandas.read_csv(run_dir / "generations.csv", comment="#")
        print(generations[["generation", "best_fitness", "mean_fitness", "viable_fraction"]]
              .to_string(index=False))

        experiment = animat.load_experiment(run_dir / "experiment.yaml")
        champion = animat.load_genome(run_dir / "champion.yaml")
        replay = animat.replay(champion, experiment, stride=10)
        fitness = replay.evaluation.fitness
        # The champion's evaluation seed places the same food: the recorded fitness comes back.
        if fitness != champion.recorded_fitness:
            sys.exit(f"replayed fitness {fitness!r} differs from the recorded "
                     f"{champion.recorded_fitness!r}")
        for phase in replay.phases:
            print(f"{phase.name}: {phase.frames} frames, {phase.summary}")

        last = generations["generation"].iloc[-1]
        plot(replay, f"champion of {experiment.name} after generation {last}: "
             f"fitness {fitness:.4g}", args.png)
        print(f"wrote {args.png}")


if __name__ == "__main__":
    main()
