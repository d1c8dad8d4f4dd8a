#!/usr/bin/env python3
"""A population from Python (ctest -L python): evaluate_many against evaluate, genome elements
as a numpy structured array, and the GA's operators, seeded."""

import pathlib
import time
import unittest

import numpy as np

import animat

SOURCE = pathlib.Path(__file__).resolve().parents[2]
GENOME = SOURCE / "experiments" / "genomes" / "chemotactic_seed6.yaml"
FIELDS = ["fitness", "viable", "displacement", "remaining", "food_steps", "cells", "chambers",
          "line", "simulated_steps"]


class EvaluateMany(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.experiment = animat.default_experiment()
        champion = animat.load_genome(GENOME)
        # Viable and not: the champion, its mutants and random genomes.
        cls.genomes = [champion] + [animat.mutate(champion, cls.experiment, s) for s in range(5)]
        cls.genomes += [animat.random_genome(7, k) for k in range(4)]

    def test_the_same_numbers_as_one_by_one_at_any_thread_count(self):
        one = [animat.evaluate(g, self.experiment, seed=11) for g in self.genomes]
        self.assertTrue(any(e.viable for e in one) and not all(e.viable for e in one))
        for threads in (1, 2, 3):
            start = time.perf_counter()
            many = animat.evaluate_many(self.genomes, self.experiment, seeds=11, threads=threads)
            print(f"evaluate_many of {len(self.genomes)} genomes, {threads} threads: "
                  f"{time.perf_counter() - start:.2f} s")
            with self.subTest(threads=threads):
                for k, e in enumerate(one):
                    for f in FIELDS:
                        np.testing.assert_array_equal(many[f][k], getattr(e, f), err_msg=f)
                    self.assertEqual(many["reason"][k], e.reason)
                self.assertEqual(many["fitness"].dtype, np.float64)
                self.assertEqual(many["remaining"].shape, (len(self.genomes), 4))

    def test_seeds(self):
        g = self.genomes[0]
        # None: each genome's recorded evaluation seed, as evaluate.
        many = animat.evaluate_many([g, g], self.experiment)
        self.assertEqual(list(many["seed"]), [g.evaluation_seed] * 2)
        self.assertEqual(many["fitness"][0], animat.evaluate(g, self.experiment).fitness)
        own = animat.evaluate_many([g, g], self.experiment, seeds=[1, 2])
        self.assertEqual(own["fitness"][1], animat.evaluate(g, self.experiment, seed=2).fitness)
        with self.assertRaisesRegex(animat.InputError, "^seeds: 1 seeds for 2 genomes$"):
            animat.evaluate_many([g, g], self.experiment, seeds=[1])
        self.assertEqual(len(animat.evaluate_many([], self.experiment)["fitness"]), 0)


class Elements(unittest.TestCase):
    def test_elements_round_trip(self):
        g = animat.load_genome(GENOME)
        rows = g.elements
        self.assertEqual(rows.dtype, animat.ELEMENT_DTYPE)
        self.assertEqual(len(rows), len(g))
        self.assertEqual(animat.ELEMENT_TYPES, "PTDIO")
        # The file's first element, as the YAML says it.
        first = g.to_yaml().split("elements:")[1].split("\n")[1]
        self.assertIn(animat.ELEMENT_TYPES[rows["type"][0]], first)
        self.assertEqual(animat.Genome(rows), g)
        moved = rows.copy()
        moved["x"][0] += 0.25
        self.assertNotEqual(animat.Genome(moved), g)
        self.assertEqual(animat.Genome(moved).elements["x"][0], rows["x"][0] + 0.25)

    def test_bad_elements_are_refused_as_a_file_would_be(self):
        rows = animat.load_genome(GENOME).elements
        for field, value, words in [("sign", 2, "sign"), ("type", 7, "type 7"),
                                    ("x", np.nan, "finite")]:
            bad = rows.copy()
            bad[field][3] = value
            with self.subTest(field=field):
                with self.assertRaisesRegex(animat.InputError, f"^elements: element 3: .*{words}"):
                    animat.Genome(bad)


class Operators(unittest.TestCase):
    def test_mutation_and_crossover_are_the_seeds(self):
        e = animat.default_experiment()
        a = animat.load_genome(GENOME)
        b = animat.random_genome(5)
        self.assertEqual(animat.mutate(a, e, 3), animat.mutate(a, e, 3))
        self.assertNotEqual(animat.mutate(a, e, 3), animat.mutate(a, e, 4))
        self.assertEqual(animat.crossover(a, b, e, 9), animat.crossover(a, b, e, 9))
        # Identical parents give the parent (genome_operators.h).
        self.assertEqual(animat.crossover(a, a, e, 9), a)
        child = animat.crossover(a, b, e, 9)
        self.assertNotIn(child, (a, b))
        # No mutation at all where every probability is 0.
        still = e.with_set([f"ga.mutation.{k}=0" for k in
                            ("p_duplication", "p_deletion", "p_type", "p_sign", "p_coord")])
        self.assertEqual(animat.mutate(a, still, 3), a)


if __name__ == "__main__":
    unittest.main()
