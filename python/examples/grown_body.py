#!/usr/bin/env python3
"""Write the adult a genome grows as a body file (experiments/bodies/), so that a scene with
`start: body` can drive that shape with a prescribed controller.

    PYTHONPATH=build/python python3 python/examples/grown_body.py GENOME EXPERIMENT OUT.yaml

The cell positions at maturation (the end of development), centred on the origin. The springs
of a body file are made from its positions, as for every `start: body` scene.
"""
import argparse

import animat


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("genome")
    ap.add_argument("experiment")
    ap.add_argument("out")
    a = ap.parse_args()
    e = animat.load_experiment(a.experiment)
    g = animat.load_genome(a.genome)
    dev = animat.replay(g, e, stride=e["development.steps"]).phase("development")
    pos = dev.positions[-1]
    pos = pos - pos.mean(axis=0)
    s = animat.body_shape(g, e)
    with open(a.out, "w") as f:
        f.write("# animat body: cell positions (u)\n")
        f.write(f"# The adult of {a.genome} at maturation under {a.experiment}: {s.kind}, "
                f"{s.cells} cells,\n# {s.chambers} chambers, {s.along:.0f} x {s.across:.0f} u, "
                "centred on the origin.\n")
        f.write("# Made by python/examples/grown_body.py.\n")
        f.write("format: animat-body\nversion: 1\ncells:\n")
        for x, y in pos:
            f.write(f"  - [{float(x)!r}, {float(y)!r}]\n")
    print(f"{a.out}: {s}")


if __name__ == "__main__":
    main()
