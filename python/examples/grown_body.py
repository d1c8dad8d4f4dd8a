#!/usr/bin/env python3
"""Write the adult a genome grows as a body file (experiments/bodies/), so that a scene with
`start: body` can drive that shape with a prescribed controller.

    PYTHONPATH=build/python python3 python/examples/grown_body.py GENOME EXPERIMENT OUT.yaml [--check]

The cell positions at maturation (the end of development), centred on the origin. The springs
of a body file are made from its positions, as for every `start: body` scene. --check writes
nothing and fails unless OUT holds what would be written (the shipped files are checked so).
"""
import argparse
import sys

import animat


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("genome")
    ap.add_argument("experiment")
    ap.add_argument("out")
    ap.add_argument("--check", action="store_true", help="compare with OUT instead of writing it")
    a = ap.parse_args()
    e = animat.load_experiment(a.experiment)
    g = animat.load_genome(a.genome)
    dev = animat.replay(g, e, stride=e["development.steps"]).phase("development")
    pos = dev.positions[-1]
    pos = pos - pos.mean(axis=0)
    s = animat.body_shape(g, e)
    text = ("# animat body: cell positions (u)\n"
            f"# The adult of {a.genome} at maturation under {a.experiment}: {s.kind}, "
            f"{s.cells} cells,\n# {s.chambers} chambers, {s.along:.0f} x {s.across:.0f} u, "
            "centred on the origin.\n# Made by python/examples/grown_body.py.\n"
            "format: animat-body\nversion: 1\ncells:\n" +
            "".join(f"  - [{float(x)!r}, {float(y)!r}]\n" for x, y in pos))
    if a.check:
        with open(a.out) as f:
            same = f.read() == text
        print(f"{a.out}: {'the same' if same else 'DIFFERENT'}")
        sys.exit(0 if same else 1)
    with open(a.out, "w") as f:
        f.write(text)
    print(f"{a.out}: {s}")


if __name__ == "__main__":
    main()
