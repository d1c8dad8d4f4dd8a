#!/usr/bin/env python3
"""A genetic algorithm written in Python over animat.evaluate_many.

The seed genome is the first viable trial of the experiment's seed search; each generation
keeps its best genome (elitism), and fills the rest with offspring of tournament winners by the
module's crossover and mutation. Every random number comes from --seed (numpy's generator picks
the parents and the operators' seeds), and evaluate_many gives the same numbers on any number
of threads, so a run is the same wherever it runs. All genomes are evaluated with one seed,
which places the same food particles for all: the best fitness never falls.

    PYTHONPATH=build/python python3 python/examples/ga_evaluate_many.py \\
        --population 8 --generations 3 --threads 2 [--check]
"""

import argparse
import time

import numpy as np

import animat


def seed_genome(experiment):
    """The first viable random genome of the experiment's seed search."""
    for trial in range(experiment["ga.seed_trials"]):
        g = animat.seed_trial(experiment, trial)
        if animat.evaluate(g, experiment).viable:
            return g
    raise SystemExit("no viable seed genome within ga.seed_trials")


def tournament(rng, fitness, size):
    entrants = rng.integers(len(fitness), size=size)
    return entrants[np.argmax(fitness[entrants])]


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--population", type=int, default=8)
    parser.add_argument("--generations", type=int, default=3)
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--threads", type=int, default=None)
    parser.add_argument("--check", action="store_true",
                        help="fail unless the best fitness never fell and some offspring grew")
    args = parser.parse_args()

    experiment = animat.default_experiment(set=[f"seed={args.seed}"])
    rng = np.random.default_rng(args.seed)
    operator_seed = lambda: int(rng.integers(2**63))  # noqa: E731
    first = seed_genome(experiment)
    population = [first] + [animat.mutate(first, experiment, operator_seed())
                            for _ in range(args.population - 1)]
    best = []
    for generation in range(args.generations + 1):
        start = time.perf_counter()
        scores = animat.evaluate_many(population, experiment, seeds=args.seed,
                                      threads=args.threads)
        fitness = np.where(scores["viable"], scores["fitness"], 0.0)
        best.append(fitness.max())
        print(f"generation {generation}: best {fitness.max():.6g}, mean {fitness.mean():.6g}, "
              f"viable {scores['viable'].mean():.0%} ({time.perf_counter() - start:.1f} s)")
        if generation == args.generations:
            break
        children = [population[int(np.argmax(fitness))]]  # the elite
        while len(children) < args.population:
            a = population[tournament(rng, fitness, 3)]
            if rng.random() < 0.5:
                b = population[tournament(rng, fitness, 3)]
                a = animat.crossover(a, b, experiment, operator_seed())
            children.append(animat.mutate(a, experiment, operator_seed()))
        population = children
    champion = population[int(np.argmax(fitness))]
    print(f"champion: {len(champion)} elements, fitness {best[-1]:.6g}")
    if args.check:
        assert all(b >= a for a, b in zip(best, best[1:])), best
        assert best[-1] > 0, best


if __name__ == "__main__":
    main()
