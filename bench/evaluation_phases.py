#!/usr/bin/env python3
"""The population of a checkpoint: its adult topologies (how many individuals share one) and the
time its evaluations spend in development, test 1 and the food tests (docs/batching.md).

    PYTHONPATH=build/python python3 bench/evaluation_phases.py [CHECKPOINT] [--repeat R]

CHECKPOINT is a checkpoint_NNNNNN.yaml with its run's experiment.yaml beside it (default: the
shipped bench/data/chemotaxis_seed1/checkpoint_000250.yaml). Each genome is evaluated on one
thread, with its own evaluation seed, three times over: as the run evaluated it; with
task=locomotion (development and test 1, no food tests); with tests.settle_steps equal to
development.steps (development alone: every grown body then fails viability (ii) before test 1).
Each figure is the median of R repeats.
"""
import argparse
import collections
import os
import statistics
import sys
import time

import yaml

import animat

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def timed(genomes, e, seeds, repeat):
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        scores = animat.evaluate_many(genomes, e, seeds=seeds, threads=1)
        times.append(time.perf_counter() - t0)
    return statistics.median(times), scores


def topology_key(genome, e, seed):
    """The adult's springs, outline and chambers, as test 1 starts: what lanes of one batch share."""
    test1 = animat.replay(genome, e, seed=seed, stride=100000).phase("test 1")
    t = test1.topologies[test1.topology[0]]
    springs = tuple(map(tuple, t["springs"].tolist()))
    return (int(test1.cells[0]), springs, tuple(t["outline"]), tuple(map(tuple, t["chambers"])))


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("checkpoint", nargs="?",
                    default=os.path.join(ROOT, "bench/data/chemotaxis_seed1/checkpoint_000250.yaml"))
    ap.add_argument("--repeat", type=int, default=3)
    args = ap.parse_args()
    c = yaml.safe_load(open(args.checkpoint, encoding="utf-8"))
    e = animat.load_experiment(os.path.join(os.path.dirname(args.checkpoint), "experiment.yaml"))
    population = c["population"]
    genomes = [animat.parse_genome(ind["genome"]) for ind in population]
    seeds = [int(ind["eval_seed"]) for ind in population]
    viable = [bool(ind["viable"]) for ind in population]
    print(f"{args.checkpoint}: generation {c['generation']}, {len(genomes)} individuals, "
          f"{sum(viable)} viable")

    keys = [topology_key(g, e, s) for g, s, v in zip(genomes, seeds, viable) if v]
    sizes = sorted(collections.Counter(keys).values(), reverse=True)
    n = len(keys)
    print(f"adult topologies of the viable individuals: {len(sizes)} distinct; class sizes "
          f"{sizes}")
    for at_least in (2, 4):
        shared = sum(s for s in sizes if s >= at_least)
        print(f"  in classes of {at_least} or more: {shared} of {n} ({100 * shared / n:.0f} %)")

    full, scores = timed(genomes, e, seeds, args.repeat)
    loco, _ = timed(genomes, e.with_set(["task=locomotion"]), seeds, args.repeat)
    steps = e["development.steps"]
    dev, dev_scores = timed(genomes, e.with_set([f"tests.settle_steps={steps}"]), seeds,
                            args.repeat)
    assert list(scores["viable"]) == viable, "the checkpoint's verdicts are not reproduced"
    assert not any(dev_scores["viable"]), "a body went on past development"
    print(f"evaluation of the {len(genomes)} on one thread (median of {args.repeat}): "
          f"{full:.2f} s")
    for name, t in (("development", dev), ("test 1", loco - dev), ("tests 2-5", full - loco)):
        print(f"  {name}: {t:.2f} s ({100 * t / full:.1f} %)")


if __name__ == "__main__":
    sys.exit(main())
