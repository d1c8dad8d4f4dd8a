#!/usr/bin/env python3
"""Tests of the animat Python module (ctest -L python).

Run from the source tree with the module on PYTHONPATH:
    PYTHONPATH=build/python python3 python/tests/test_animat.py
ANIMAT_BINARY, if set, is build/animat: its results are compared with the module's.
"""

import os
import pathlib
import subprocess
import tempfile
import unittest

import numpy as np

import animat

SOURCE = pathlib.Path(__file__).resolve().parents[2]
EXPERIMENTS = SOURCE / "experiments"
CHAMPION = EXPERIMENTS / "genomes" / "chemotactic_seed6.yaml"
BINARY = os.environ.get("ANIMAT_BINARY")


class Inputs(unittest.TestCase):
    def test_version(self):
        self.assertRegex(animat.__version__, r"^\d+\.\d+\.\d+$")

    def test_first_party_plugins_are_found(self):
        names = {(p["kind"], p["name"]) for p in animat.plugins()}
        for part in [("backend", "native"), ("backend", "box2d"), ("controller", "grn"),
                     ("controller", "waveform"), ("task", "chemotaxis"), ("task", "locomotion")]:
            self.assertIn(part, names)
        self.assertEqual(animat.skipped_plugins(), [])

    def test_experiment_fields_and_overrides(self):
        e = animat.load_experiment(EXPERIMENTS / "chemotaxis.yaml", set=["ga.population=20"])
        self.assertEqual(e.name, "chemotaxis")
        self.assertEqual(e.task, "chemotaxis")
        self.assertEqual(e.population, 20)
        self.assertEqual(e.generations, 250)
        self.assertEqual(e["ga.population"], 20)
        self.assertEqual(e["backend"], "native")
        self.assertIn("physics.spring_k", e.keys())
        self.assertEqual(e.with_set(["seed=7"]).seed, 7)
        self.assertEqual(e.seed, 1)  # with_set leaves the original as it was
        with self.assertRaises(KeyError):
            e["physics.no_such_key"]

    def test_default_experiment_is_the_embedded_quick(self):
        e = animat.default_experiment()
        self.assertEqual(e.name, "quick")
        self.assertEqual(e.to_yaml(), animat.load_experiment(EXPERIMENTS / "quick.yaml").to_yaml())
        again = animat.parse_experiment(e.to_yaml())
        self.assertEqual(again.to_yaml(), e.to_yaml())

    def test_genome_file(self):
        g = animat.load_genome(CHAMPION)
        self.assertEqual(g.origin["experiment"], "../chemotaxis_any_shape.yaml")
        self.assertEqual(g.recorded_fitness, float(g.origin["fitness"]))
        self.assertEqual(g.evaluation_seed, int(g.origin["evaluation_seed"]))
        self.assertEqual(animat.parse_genome(g.to_yaml()), g)
        self.assertGreater(len(g), 0)

    def test_random_genome_is_the_clis(self):
        g = animat.random_genome(seed=3, index=2)
        self.assertEqual(g, animat.random_genome(3, 2))
        self.assertNotEqual(g, animat.random_genome(3, 1))
        if BINARY:
            cli = subprocess.run([BINARY, "genome", "--random", "--seed", "3", "--index", "2"],
                                 check=True, capture_output=True, text=True).stdout
            self.assertEqual(animat.parse_genome(cli), g)


class BadInput(unittest.TestCase):
    def test_missing_files_raise_with_the_librarys_message(self):
        with self.assertRaises(animat.InputError) as caught:
            animat.load_genome("no/such/genome.yaml")
        self.assertIn("no/such/genome.yaml", str(caught.exception))
        self.assertNotIn("\n", str(caught.exception))
        with self.assertRaises(ValueError):  # InputError is a ValueError
            animat.load_experiment("no/such/experiment.yaml")

    def test_bad_content_raises(self):
        with self.assertRaisesRegex(ValueError, "did you mean 'physics.spring_k'"):
            animat.default_experiment(set=["physics.spring_kk=1"])
        with self.assertRaisesRegex(ValueError, "<bad>"):
            animat.parse_genome("format: animat-genome\nversion: 1\nelements: 3\n", "<bad>")
        with self.assertRaises(ValueError):
            animat.load_plugins("no/such/folder")

    def test_unknown_backend_raises_when_run(self):
        e = animat.default_experiment(set=["backend=nonesuch"])
        with self.assertRaisesRegex(ValueError, "unknown backend 'nonesuch'"):
            animat.evaluate(animat.random_genome(1), e)

    def test_bad_arguments_raise(self):
        g, e = animat.random_genome(1), animat.default_experiment()
        with self.assertRaises(ValueError):
            animat.assay(g, e, placements=3)
        with self.assertRaises(ValueError):
            animat.replay(g, e, stride=0)
        with self.assertRaises(TypeError):
            animat.evaluate("not a genome", e)


class Runs(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.genome = animat.load_genome(CHAMPION)
        cls.experiment = animat.load_experiment(EXPERIMENTS / "chemotaxis_any_shape.yaml")

    def test_evaluation_reproduces_the_recorded_fitness(self):
        ev = animat.evaluate(self.genome, self.experiment)
        self.assertTrue(ev.viable, ev.reason)
        self.assertEqual(ev.reason, "")
        self.assertEqual(ev.fitness, self.genome.recorded_fitness)  # to the bit
        self.assertGreater(ev.cells, 2)
        self.assertGreater(ev.displacement, 0)
        self.assertEqual(ev.remaining.shape, (4,))
        self.assertEqual(ev.remaining.dtype, np.float64)
        self.assertEqual(ev.food_steps.shape, (4,))
        self.assertGreater(ev.simulated_steps, 0)
        # Another seed places other food particles.
        self.assertNotEqual(animat.evaluate(self.genome, self.experiment, seed=1).fitness,
                            ev.fitness)

    @unittest.skipUnless(BINARY, "ANIMAT_BINARY not set")
    def test_the_cli_reproduces_it_too(self):
        with tempfile.TemporaryDirectory() as tmp:
            out = subprocess.run([BINARY, "replay", str(CHAMPION), "--html",
                                  os.path.join(tmp, "r.html")],
                                 check=True, capture_output=True, text=True).stdout
        self.assertIn("identical", out)

    def test_replay(self):
        r = animat.replay(self.genome, self.experiment)
        self.assertEqual(r.evaluation.fitness, self.genome.recorded_fitness)
        self.assertEqual([p.name for p in r.phases],
                         ["development", "test 1", "test 2", "test 3", "test 4", "test 5"])
        self.assertEqual(r.stride, 1)
        for p in r.phases:
            n = p.frames
            self.assertEqual(p.positions.shape, (n, p.cells.max(), 2))
            self.assertEqual(p.positions.dtype, np.float64)
            self.assertEqual(p.activation.shape, (n, p.cells.max()))
            self.assertEqual(p.centre_of_mass.shape, (n, 2))
            self.assertEqual(p.step[0], 0)
            self.assertTrue(np.all(np.diff(p.step) == 1))  # every step at stride 1
            self.assertEqual(r.state(p.name).shape, (n, p.cells.max(), len(r.channels)))
            self.assertEqual(p.food is None, p.name in ("development", "test 1"))
            if p.name != "development":
                self.assertTrue(np.all(p.cells == r.evaluation.cells))
                self.assertFalse(np.isnan(p.positions).any())
                np.testing.assert_allclose(p.centre_of_mass, p.positions.mean(axis=1))
        # The zygote: one cell at the origin.
        dev = r.phase("development")
        self.assertEqual(dev.cells[0], 1)
        np.testing.assert_array_equal(dev.positions[0, 0], [0.0, 0.0])
        self.assertTrue(np.isnan(dev.positions[0, 1:]).all())
        # Test 1 starts where development ended; tests 2-5 from one snapshot of test 1's end.
        np.testing.assert_array_equal(r.phase("test 1").positions[0], dev.positions[-1])
        end_of_test1 = r.phase("test 1").positions[-1]
        for name in ("test 2", "test 3", "test 4", "test 5"):
            np.testing.assert_array_equal(r.phase(name).positions[0], end_of_test1)
        self.assertIn("input food", r.channels)

    def test_replay_stride(self):
        r = animat.replay(self.genome, self.experiment, stride=100)
        p = r.phase("test 1")
        self.assertEqual(p.step[1], 100)
        self.assertEqual(p.step[-1], self.experiment["tests.locomotion_steps"])

    def test_assay(self):
        a = animat.assay(self.genome, self.experiment, placements=4, seed=2)
        self.assertEqual(a.evaluation.fitness, self.genome.recorded_fitness)
        self.assertEqual(a.verdict, ("swims" if a.swims else "does not swim") + ", " +
                         ("chemotactic" if a.chemotactic else "not chemotactic"))
        self.assertGreater(a.body_length, 0)
        for side in (a.left, a.right):
            self.assertEqual(side.placements, 2)
            self.assertTrue(0 <= side.reach_signal <= 1 and 0 <= side.reach_blind <= 1)
        rows = a.csv.splitlines()
        self.assertTrue(rows[0].startswith("placement,side,"))
        self.assertEqual(len(rows), 1 + 4)
        self.assertIn("verdict", a.report)
        self.assertEqual(a.shape.kind, "chambered")
        self.assertIn("shape: chambered: 12 cells", a.report)
        if BINARY:
            cli = subprocess.run([BINARY, "assay", str(CHAMPION), "--placements", "4", "--seed",
                                  "2"], check=True, capture_output=True, text=True).stdout
            self.assertIn(a.report, cli)


    def test_robustness(self):
        r = animat.robustness(self.genome, self.experiment, "perturbation.dead_cells=0,3",
                              draws=2, placements=4, seed=2)
        self.assertEqual((r.key, r.draws, len(r.levels)), ("perturbation.dead_cells", 2, 2))
        self.assertEqual([l.size for l in r.levels], [0.0, 3.0])
        intact = animat.assay(self.genome, self.experiment, placements=4, seed=2)
        both = (intact.left.reach_signal + intact.right.reach_signal) / 2
        self.assertEqual(list(r.levels[0].reach_signal), [both, both])
        for level in r.levels:
            self.assertEqual(len(level.reach_blind), 2)
            self.assertLessEqual(level.chemotactic + level.not_viable, 2)
        self.assertEqual(len(r.csv.splitlines()), 1 + 4)
        self.assertIn("<svg", r.svg("dead cells"))
        self.assertIn("perturbation.dead_cells", r.table)
        for bad in ("perturbation.dead_cells", "perturbation.seed=1,2", "nonsense=1"):
            with self.assertRaises(ValueError, msg=bad):
                animat.robustness(self.genome, self.experiment, bad, placements=4)
        with self.assertRaisesRegex(ValueError, "draws"):
            animat.robustness(self.genome, self.experiment, "perturbation.dead_cells=1", draws=0)
        if BINARY:
            cli = subprocess.run([BINARY, "robustness", str(CHAMPION), "--sweep",
                                  "perturbation.dead_cells=0,3", "--draws", "2", "--placements",
                                  "4", "--seed", "2"], check=True, capture_output=True,
                                 text=True).stdout
            self.assertIn(r.table, cli)

    def test_body_shape_and_the_seed_search(self):
        shape = animat.body_shape(self.genome, self.experiment)
        self.assertEqual((shape.kind, shape.cells), ("chambered", 12))
        self.assertGreater(shape.chambers, 0)
        self.assertGreater(shape.along, shape.across)
        line = animat.load_genome(SOURCE / "docs" / "chemotaxis" / "study_any_shape" / "seed_1" /
                                  "champion.yaml")
        s = animat.body_shape(line, self.experiment)
        self.assertEqual((s.kind, s.chambers, s.across), ("line", 0, 0.0))
        bent = animat.body_shape(line, self.experiment.with_set(
            ["development.placement_jitter_deg=5"]))
        self.assertEqual(bent.kind, "chambered")
        # The seed search's trials, as a run draws them: the same trial, the same genome.
        e = self.experiment.with_set(["seed=3"])
        self.assertEqual(animat.seed_trial(e, 7), animat.seed_trial(e, 7))
        self.assertNotEqual(animat.seed_trial(e, 7), animat.seed_trial(e, 8))
        with self.assertRaises(Exception):
            animat.seed_trial(e, -1)


class Plugins(unittest.TestCase):
    def test_a_plugin_folder_loads_once(self):
        # The example task plugin (plugins/examples/example_task.c), built beside the module.
        folder = pathlib.Path(animat.__file__).resolve().parents[2] / "plugin_examples"
        added = animat.load_plugins(folder)
        self.assertEqual([(p["kind"], p["name"]) for p in added], [("task", "distance")])
        self.assertEqual(animat.load_plugins(folder), [])
        e = animat.default_experiment(set=["task=distance"])
        g = animat.load_genome(CHAMPION)
        ev = animat.evaluate(g, e)
        self.assertTrue(ev.viable, ev.reason)
        self.assertEqual(ev.fitness, ev.displacement)  # its fitness: test 1's displacement


class Backends(unittest.TestCase):
    def test_native_and_box2d_run_the_same_scene(self):
        g = animat.load_genome(CHAMPION)
        # Test 1 alone, short: the body of the champion swimming on each backend.
        e = animat.load_experiment(EXPERIMENTS / "chemotaxis.yaml",
                                   set=["task=locomotion", "tests.locomotion_steps=300"])
        native = animat.evaluate(g, e)
        box2d = animat.evaluate(g, e.with_set(["backend=box2d"]))
        self.assertTrue(native.viable and box2d.viable, (native.reason, box2d.reason))
        self.assertEqual(native.cells, box2d.cells)
        self.assertNotEqual(native.displacement, box2d.displacement)
        r = animat.replay(g, e.with_set(["backend=box2d"]), stride=50)
        self.assertEqual(r.backend, "box2d")
        self.assertEqual(r.evaluation.fitness, box2d.fitness)


if __name__ == "__main__":
    unittest.main(verbosity=2)
