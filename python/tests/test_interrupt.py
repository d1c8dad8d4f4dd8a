#!/usr/bin/env python3
"""Ctrl-C stops a long assay and a long evaluate_many (ctest -L python): SIGINT to a child
running one must end it with KeyboardInterrupt soon after, not when the work is done."""

import pathlib
import signal
import subprocess
import sys
import time
import unittest

SOURCE = pathlib.Path(__file__).resolve().parents[2]
GENOME = SOURCE / "experiments" / "genomes" / "chemotactic_seed6.yaml"

CHILD = """
import sys, animat
g, e = animat.load_genome(sys.argv[1]), animat.default_experiment()
print("started", flush=True)
try:
    {call}
except KeyboardInterrupt:
    print("interrupted", flush=True)
    sys.exit(3)
print("finished", flush=True)
"""


class CtrlC(unittest.TestCase):
    def interrupted_within(self, call, seconds):
        child = subprocess.Popen([sys.executable, "-c", CHILD.format(call=call), str(GENOME)],
                                 stdout=subprocess.PIPE, text=True)
        self.assertEqual(child.stdout.readline().strip(), "started")
        time.sleep(3)
        sent = time.perf_counter()
        child.send_signal(signal.SIGINT)
        out, _ = child.communicate(timeout=120)
        waited = time.perf_counter() - sent
        print(f"{call}: ended {waited:.2f} s after SIGINT")
        self.assertEqual((child.returncode, out.strip()), (3, "interrupted"))
        self.assertLess(waited, seconds)

    def test_an_assay(self):
        # 1000 foraging food tests and 2000 placements: many minutes uninterrupted.
        self.interrupted_within("animat.assay(g, e, placements=2000, forage_tests=1000)", 30)

    def test_evaluate_many(self):
        self.interrupted_within(
            "animat.evaluate_many([animat.mutate(g, e, s) for s in range(2000)], e)", 30)


if __name__ == "__main__":
    unittest.main()
