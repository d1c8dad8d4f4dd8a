#!/usr/bin/env python3
"""A census of body shapes: how many bodies are lines (no chamber, every cell on one axis), chains
or chambered, under the division rule of an experiment and under other rules set over it.

    PYTHONPATH=build/python python3 python/examples/shape_census.py [--seeds 20] [--viable 5]
        [--champions DIR ...] [--runs DIR ...]

Prints Markdown tables of
  - the seed genomes of seeds 1..N (the first viable trial of each run's seed search) and the
    first --viable viable trials of each seed's search, found under the experiment's rule and
    grown under each;
  - genomes named on the command line (--champions: run folders or genome files), grown under
    each rule;
  - over generations (--runs: run folders): the shape of each generation's best (champions.yaml),
    the first that is a line, the first after it that is not, and whether a line comes back.
"""
import argparse
import os
import sys

import yaml

import animat

RULES = [
    ("pi (L - R), the rule before", []),
    ("rotation_max 90 deg", ["development.rotation_max_deg=90"]),
    ("rotation_max 135 deg", ["development.rotation_max_deg=135"]),
    ("jitter 1 deg", ["development.placement_jitter_deg=1"]),
    ("jitter 5 deg", ["development.placement_jitter_deg=5"]),
]
KINDS = ("line", "chain", "chambered")


def counts(shapes):
    n = len(shapes)
    c = {k: sum(s.kind == k for s in shapes) for k in KINDS}
    return n, c


def row(name, shapes, extra=""):
    n, c = counts(shapes)
    mean_across = sum(s.across for s in shapes) / n if n else float("nan")
    return (f"| {name} | {n} | {c['line']} | {c['chain']} | {c['chambered']} | "
            f"{mean_across:.1f} |{extra}")


HEADER = ("| rule | bodies | lines | chains | chambered | mean extent across (u) |{}\n"
          "|---|---|---|---|---|---|{}")


def seed_search(e, viable_wanted, max_trials):
    """The first `viable_wanted` viable trials of e's seed search: [(trial, genome)]."""
    found = []
    for t in range(max_trials):
        g = animat.seed_trial(e, t)
        if animat.evaluate(g, e).viable:
            found.append((t, g))
            if len(found) == viable_wanted:
                break
    return found


def census_of_seeds(base, seeds, viable):
    """Seed searches under the experiment's own rule; each genome found grown under every rule
    (viability (i)-(iii) rest on the network's dynamics, and a rule moves only where daughters
    land)."""
    found = {}
    for s in range(1, seeds + 1):
        e = base.with_set([f"seed={s}"])
        found[s] = seed_search(e, viable, e["ga.seed_trials"])
    trials = sorted(f[0][0] + 1 for f in found.values() if f)
    print(f"### Seed genomes of seeds 1-{seeds} and the first {viable} viable random genomes of "
          f"each seed's search ({base.source}; median {trials[len(trials) // 2]} trials to a "
          f"seed genome), each grown under each rule\n")
    print(HEADER.format(" seed genomes that are lines |", "---|"))
    for name, sets in RULES:
        seed_shapes, all_shapes = [], []
        for s, genomes in found.items():
            e = base.with_set([f"seed={s}"] + sets)
            shapes = [animat.body_shape(g, e) for _, g in genomes]
            if shapes:
                seed_shapes.append(shapes[0])
            all_shapes += shapes
        n, c = counts(seed_shapes)
        print(row(name, all_shapes, f" {c['line']} of {n} |"))
        sys.stdout.flush()
    print()


def experiment_of(path):
    """A genome file or a run folder's champion, with the experiment it names or its run's;
    GENOME=EXPERIMENT for a genome file that names none."""
    if "=" in path:
        genome, experiment = path.split("=", 1)
        return animat.load_genome(genome), animat.load_experiment(experiment)
    if os.path.isdir(path):
        return animat.load_genome(os.path.join(path, "champion.yaml")), animat.load_experiment(
            os.path.join(path, "experiment.yaml"))
    g = animat.load_genome(path)
    origin = yaml.safe_load(open(path)).get("origin", {})
    e = animat.load_experiment(os.path.join(os.path.dirname(path), origin["experiment"]))
    seed = origin.get("seed")
    return g, e.with_set([f"seed={seed}"]) if seed is not None else e


def census_of_genomes(paths):
    print(f"### {len(paths)} genomes, each grown under its own experiment and each rule\n")
    print("| genome | " + " | ".join(name for name, _ in RULES) + " |")
    print("|---|" + "---|" * len(RULES))
    per_rule = [[] for _ in RULES]
    for path in paths:
        g, e = experiment_of(path)
        cells = []
        for k, (_, sets) in enumerate(RULES):
            s = animat.body_shape(g, e.with_set(sets))
            per_rule[k].append(s)
            cells.append(f"{s.kind} {s.cells}, {s.chambers}, {s.along:.0f} / {s.across:.0f}")
        print(f"| {path.split('=')[0]} | " + " | ".join(cells) + " |")
    print("| lines | " + " | ".join(f"{counts(s)[1]['line']} of {len(s)}" for s in per_rule) +
          " |\n")
    print("(each cell: class, cells, chambers, extent along / across the principal axis in u)\n")


def census_of_runs(runs):
    print("### Over generations: the shape of each generation's best\n")
    print("| run | generations | lines among the best | first line | leaves the line | "
          "comes back to a line | shapes (generation: class cells/chambers) |")
    print("|---|---|---|---|---|---|---|")
    for run in runs:
        e = animat.load_experiment(os.path.join(run, "experiment.yaml"))
        kept = yaml.safe_load(open(os.path.join(run, "champions.yaml")))
        shapes = [(k["generation"], animat.body_shape(
            animat.parse_genome(yaml.safe_dump(k["genome"])), e)) for k in kept]
        first_line = next((g for g, s in shapes if s.kind == "line"), None)
        leaves = None if first_line is None else next(
            (g for g, s in shapes if g > first_line and s.kind != "line"), None)
        back = leaves is not None and any(s.kind == "line" for g, s in shapes if g > leaves)
        lines = sum(s.kind == "line" for _, s in shapes)
        changes, last = [], None
        for g, s in shapes:
            label = f"{s.kind} {s.cells}/{s.chambers}"
            if label != last:
                changes.append(f"{g}: {label}")
                last = label
        never = lambda g: "never" if g is None else g
        print(f"| {run} | {len(shapes)} | {lines} | {never(first_line)} | {never(leaves)} | "
              f"{'yes' if back else 'no'} | "
              f"{'; '.join(changes[:12])}{' ...' if len(changes) > 12 else ''} |")
    print()


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--experiment", default="experiments/chemotaxis.yaml")
    ap.add_argument("--seeds", type=int, default=20, help="seeds 1..N (0: skip)")
    ap.add_argument("--viable", type=int, default=5, help="viable trials per seed")
    ap.add_argument("--champions", nargs="*", default=[],
                    help="run folders, genome files, or GENOME=EXPERIMENT")
    ap.add_argument("--runs", nargs="*", default=[], help="run folders with champions.yaml")
    ap.add_argument("--threads", type=int, default=1)
    a = ap.parse_args()
    animat.set_threads(a.threads)
    if a.seeds > 0:
        census_of_seeds(animat.load_experiment(a.experiment), a.seeds, a.viable)
    if a.champions:
        census_of_genomes(a.champions)
    if a.runs:
        census_of_runs(a.runs)


if __name__ == "__main__":
    main()
