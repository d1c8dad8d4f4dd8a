#!/usr/bin/env python3
"""Every numeric argument of the module against its CLI flag (ctest -L python).

Each value (NaN, inf, negative, huge, ...) is given to the flag as the text Python writes for
it and to the argument as the number: both must refuse it, with the same words after the
option's name. ANIMAT_BINARY is build/animat; PYTHONPATH holds the module.
"""

import os
import pathlib
import subprocess
import unittest

import animat

SOURCE = pathlib.Path(__file__).resolve().parents[2]
GENOME = SOURCE / "experiments" / "genomes" / "chemotactic_seed6.yaml"
BINARY = os.environ["ANIMAT_BINARY"]
NAN, INF = float("nan"), float("inf")

# (CLI command before the flag, flag, Python call taking the value, the argument's name)
G = str(GENOME)
# After the flag: an output that cannot be written, so that a value the CLI takes ends the
# command at its start instead of running it.
STOP = {"assay": ["--csv", "/nonexistent/out.csv"], "replay": ["--html", "/nonexistent/r.html"],
        "genome": []}


def calls():
    g, e = animat.load_genome(GENOME), animat.default_experiment()
    return [
        (["assay", G], "--placements", lambda v: animat.assay(g, e, placements=v), "placements"),
        (["assay", G], "--seed", lambda v: animat.assay(g, e, seed=v), "seed"),
        (["assay", G], "--eval-seed", lambda v: animat.assay(g, e, eval_seed=v), "eval_seed"),
        (["assay", G], "--min-reach", lambda v: animat.assay(g, e, min_reach=v), "min_reach"),
        (["assay", G], "--min-advantage", lambda v: animat.assay(g, e, min_advantage=v),
         "min_advantage"),
        (["assay", G], "--min-travel", lambda v: animat.assay(g, e, min_travel=v), "min_travel"),
        (["assay", G], "--min-lengths", lambda v: animat.assay(g, e, min_lengths=v),
         "min_lengths"),
        (["assay", G], "--max-lengths", lambda v: animat.assay(g, e, max_lengths=v),
         "max_lengths"),
        (["assay", G], "--forage-tests", lambda v: animat.assay(g, e, forage_tests=v),
         "forage_tests"),
        (["assay", G], "--threads", lambda v: animat.set_threads(v), "n"),
        (["assay", G], "--threads", lambda v: animat.evaluate_many([g], e, threads=v), "threads"),
        (["assay", G], "--eval-seed", lambda v: animat.evaluate(g, e, seed=v), "seed"),
        (["assay", G], "--eval-seed", lambda v: animat.evaluate_many([g], e, seeds=v), "seeds"),
        (["replay", G], "--eval-seed", lambda v: animat.replay(g, e, seed=v), "seed"),
        (["replay", G], "--stride", lambda v: animat.replay(g, e, stride=v), "stride"),
        (["genome", "--random"], "--seed", lambda v: animat.random_genome(v), "seed"),
        (["genome", "--random"], "--index", lambda v: animat.random_genome(1, v), "index"),
        (["genome", "--random"], "--seed", lambda v: animat.mutate(g, e, v), "seed"),
        (["genome", "--random"], "--seed", lambda v: animat.crossover(g, g, e, v), "seed"),
    ]


def cli_refusal(command, flag, text):
    """The message of the CLI's refusal, after 'animat: FLAG: '."""
    r = subprocess.run([BINARY, *command, flag, text, *STOP[command[0]]], capture_output=True,
                       text=True)
    assert r.returncode == 2, (command, flag, text, r.returncode, r.stderr)
    line = r.stderr.strip()
    prefix = f"animat: {flag}: "
    assert line.startswith(prefix), line
    return line[len(prefix):]


class Options(unittest.TestCase):
    def test_every_flag_and_its_argument_refuse_a_value_alike(self):
        values = [NAN, INF, -INF, -1, -1.5, 10**30, 2**31 - 1, 2**64, 1e300, 0.5, 10**6]
        for command, flag, call, name in calls():
            refused = 0
            for value in values:
                text = str(value)
                # What the CLI takes, the module takes too (not run here: they may be long).
                r = subprocess.run([BINARY, *command, flag, text, *STOP[command[0]]],
                                   capture_output=True, text=True)
                if "animat: " + flag + ": " not in r.stderr:
                    continue
                with self.subTest(flag=flag, argument=name, value=text):
                    cli = cli_refusal(command, flag, text)
                    with self.assertRaises(animat.InputError) as caught:
                        call(value)
                    self.assertEqual(str(caught.exception), f"{name}: {cli}")
                    refused += 1
            self.assertGreaterEqual(refused, 4, flag)  # nan, inf, -inf and -1.5 at least

    def test_each_refuses_the_values_of_the_issue(self):
        # These flipped chemotactic_seed6's verdict or ran for ever before.
        g, e = animat.load_genome(GENOME), animat.default_experiment()
        for kw in [{"min_reach": NAN}, {"min_advantage": INF}, {"min_reach": 1.5},
                   {"min_travel": -1}, {"forage_tests": 10**6}, {"placements": 2**31 - 1},
                   {"placements": 3}, {"min_lengths": 3, "max_lengths": 2}]:
            with self.subTest(**{k: str(v) for k, v in kw.items()}):
                with self.assertRaises(animat.InputError):
                    animat.assay(g, e, **kw)
        self.assertEqual(cli_refusal(["assay", G], "--forage-tests", "1000000"),
                         "1000000 is outside [1, 1000]")
        with self.assertRaisesRegex(animat.InputError,
                                    r"^forage_tests: 1000000 is outside \[1, 1000\]$"):
            animat.assay(g, e, forage_tests=10**6)
        # The checks across options, in the CLI's words.
        with self.assertRaisesRegex(animat.InputError, r"^placements: 3 is odd"):
            animat.assay(g, e, placements=3)
        r = subprocess.run([BINARY, "assay", G, "--placements", "3", *STOP["assay"]],
                           capture_output=True, text=True)
        self.assertIn("--placements: 3 is odd", r.stderr)
        with self.assertRaisesRegex(animat.InputError, r"^min_lengths 3 exceeds max_lengths 2$"):
            animat.assay(g, e, min_lengths=3, max_lengths=2)

    def test_what_is_no_number_is_a_type_error(self):
        g, e = animat.load_genome(GENOME), animat.default_experiment()
        for value in [True, "4", None, [4]]:
            with self.subTest(value=repr(value)):
                with self.assertRaisesRegex(TypeError, "^placements: expected a number"):
                    animat.assay(g, e, placements=value)

    def test_numbers_of_numpy_are_numbers(self):
        import numpy as np
        a = animat.random_genome(np.uint64(3), np.int64(2))
        self.assertEqual(a, animat.random_genome(3, 2))


if __name__ == "__main__":
    unittest.main()
