#!/usr/bin/env python3
"""The figures README.md and docs/ quote, checked against the commands that produce them.

Each figure below runs its command (each under a minute) and formats what it prints the way the
page quotes it; the check fails when a page no longer holds that text: a number edited by hand,
or a change to the program that moved the figure. docs/figures.md lists these and the longer
figures (with their commands, dates and commits), which are re-run by hand.

    check_figures.py --animat build/animat [--root DIR] [--only ID] [--list] [--self-test]
                     [--write-cli-reference]
"""
import argparse
import os
import re
import shutil
import subprocess
import sys
import tempfile

FIGURES = {}


def figure(fid, pages):
    def register(fn):
        FIGURES[fid] = (pages, fn)
        return fn
    return register


def minus(text):
    """The pages write negative numbers with a minus sign (U+2212)."""
    return text.replace("-", "\u2212")


class Runner:
    def __init__(self, animat, root):
        self.animat, self.root = animat, root

    def __call__(self, *args):
        out = subprocess.run([self.animat, *args], cwd=self.root, capture_output=True, text=True,
                             timeout=300)
        if out.returncode != 0:
            raise RuntimeError(f"animat {' '.join(args)}: exit {out.returncode}: {out.stderr}")
        return out.stdout


SHIPPED = [f"experiments/genomes/chemotactic_seed{s}.yaml" for s in (2, 6, 9)]
TURNERS = [f"experiments/genomes/turner_seed{s}.yaml" for s in (6, 8)]
STUDY = [f"docs/chemotaxis/study/seed_{s}" for s in range(1, 11)]
ANY_SHAPE = [f"docs/chemotaxis/study_any_shape/seed_{s}" for s in range(1, 11)]
LONGER = [f"docs/chemotaxis/study_any_shape_500/seed_{s}" for s in (1, 2, 3, 9)]
PILOTS = "docs/chemotaxis/pilots"
SURFACE = "docs/beyond/surface"


def summary_table(run, inputs):
    """The Markdown table `animat summary` prints, one needle a line, and its count ("2 of 10")."""
    out = run("summary", *inputs)
    count = re.search(r"^chemotactic: (\d+ of \d+)$", out, re.M).group(1)
    return [l for l in out.splitlines() if l.startswith("|")], count


@figure("reproduction.study_table", ["docs/reproduction.md"])
def study_table(run):
    """The ten-seed study's table: `animat summary` of the ten runs kept in docs/chemotaxis/study/
    (each run's champion, experiment, generations.csv and provenance)."""
    table, count = summary_table(run, STUDY)
    return table + [f"**Chemotactic champions: {count}**"]


@figure("reproduction.any_shape_table", ["docs/reproduction.md"])
def any_shape_table(run):
    """The study without a shape rule (experiments/chemotaxis_any_shape.yaml), kept in
    docs/chemotaxis/study_any_shape/."""
    table, count = summary_table(run, ANY_SHAPE)
    return table + [f"**Chemotactic champions: {count}**"]


@figure("reproduction.longer_runs", ["docs/reproduction.md"])
def longer_runs(run):
    """Four of the runs without a shape rule resumed to 500 generations (kept in
    docs/chemotaxis/study_any_shape_500/)."""
    table, _ = summary_table(run, LONGER)
    return table


@figure("reproduction.pilots", ["docs/reproduction.md"])
def pilots(run):
    """The table of the shape options' pilots (kept in docs/chemotaxis/pilots/)."""
    root = os.path.join(run.root, PILOTS)
    table, _ = summary_table(run, [f"{PILOTS}/{d}" for d in sorted(os.listdir(root))])
    return table


@figure("reproduction.shipped_champions", ["docs/reproduction.md"])
def shipped_champions(run):
    """The table of the three shipped champions and their recorded fitness."""
    needles, _ = summary_table(run, SHIPPED)
    fitness = []
    for g in SHIPPED:
        m = re.search(r"^score card: fitness (\S+)$", run("assay", g, "--placements", "2",
                                                         "--forage-tests", "1"), re.M)
        fitness.append(m.group(1))
    needles.append(f"({', '.join(fitness)})")
    return needles


@figure("reproduction.shipped_turners", ["docs/reproduction.md"])
def shipped_turners(run):
    """The table of the study's two shipped turners."""
    needles, _ = summary_table(run, TURNERS)
    return needles


@figure("reproduction.seed6_assay", ["docs/reproduction.md"])
def seed6_assay(run):
    """The seed-6 champion's assay table."""
    out = run("assay", "experiments/genomes/chemotactic_seed6.yaml")
    side = {}
    for name in ("left", "right"):
        m = re.search(rf"^  {name}\s+\d+\s+(\S+)/(\S+)\s+(\S+) / (\S+)\s+(\S+) / (\S+)\s+\S+ / \S+"
                      rf"\s+(\S+) / (\S+)\s+(\S+)$", out, re.M)
        side[name] = [float(x) for x in m.groups()]
    body = float(re.search(r"^body: \d+ cells, (\S+) u long", out, re.M).group(1))
    forage = re.search(r"(\d+) particles with the signal, (\d+) blind", out)
    L, R = side["left"], side["right"]
    f0 = lambda v: minus(f"{v:.0f}")
    f2 = lambda v: minus(f"{v:.2f}")
    signed = lambda v: minus(f"{v:+.0f}")
    return [
        f"| reached with the signal / blind | **{L[0]:.2f}** / {L[1]:.2f} | **{R[0]:.2f}** / {R[1]:.2f} |",
        f"| final centre-of-mass distance with the signal / blind | {f0(L[2])} / {f0(L[3])} u | "
        f"{f0(R[2])} / {f0(R[3])} u |",
        f"| distance closed with the signal / blind | {f2(L[4])} / {f2(L[5])} | {f2(R[4])} / {f2(R[5])} |",
        f"| turn toward the food with the signal / blind | **{signed(L[6])}** / {f0(L[7])} degrees | "
        f"**{signed(R[6])}** / {f0(R[7])} degrees |",
        f"| median travel to the food | {L[8] / body:.1f} body lengths | {R[8] / body:.1f} body lengths |",
        f"| foraging, 60,000 steps | {forage.group(1)} particles with the signal, {forage.group(2)} blind | |",
    ]


@figure("reproduction.spinner_geometry", ["docs/reproduction.md"])
def spinner_geometry(run):
    """The spinner of the earlier study (experiments/genomes/spinner_seed8.yaml) at the paper's
    geometry and at its own (--experiment-geometry), and the sentences quoting the latter."""
    def assayed(*extra):
        out = run("assay", "experiments/genomes/spinner_seed8.yaml", *extra)
        m = re.search(r"reached with the signal: left (\S+), right (\S+); blind: left (\S+), "
                      r"right (\S+); median travel to the food (\S+) / (\S+) body lengths", out)
        final = [float(re.search(rf"^  {side}\s+\d+\s+\S+\s+(\S+) / ", out, re.M).group(1))
                 for side in ("left", "right")]
        d = float(re.search(r"^  test 1: d = (\S+) u", out, re.M).group(1))
        fitness = float(re.search(r"^score card: fitness (\S+)$", out, re.M).group(1))
        return m.groups(), final, d, fitness
    (ls, rs, lb, rb, _, _), _, _, _ = assayed()
    paper = (f"# the paper's geometry: {ls} / {lb} on both sides" if (ls, lb) == (rs, rb) else
             f"# the paper's geometry: {ls} / {lb} left, {rs} / {rb} right")
    (ls, rs, lb, rb, tl, tr), final, d, fitness = assayed("--experiment-geometry")
    travel = sorted([tl, tr], key=float)
    return [paper,
            f"# its own: {ls} / {lb} left, {rs} / {rb} right, travel {tl} / {tr} body lengths",
            f"(its centre of mass moves {d:.2f} u in test 1)",
            f"still {min(final):.0f}-{max(final):.0f} u away, after a median\n"
            f"travel of {travel[0]}-{travel[1]} body lengths.",
            f"--experiment-geometry` scores it {fitness:.2f})"]


def assay_row(run, genome, *sets):
    """`| name | reached with the signal, left / right | blind, left / right | verdict |` of the
    assay of a genome under `--set` assignments."""
    args = ["assay", genome]
    for s in sets:
        args += ["--set", s]
    out = run(*args)
    m = re.search(r"reached with the signal: left (\S+), right (\S+); blind: left (\S+), "
                  r"right (\S+);", out)
    verdict = re.search(r"^verdict: ([^(]+) \(", out, re.M).group(1)
    name = os.path.basename(genome).removesuffix(".yaml")
    ls, rs, lb, rb = m.groups()
    return f"| `{name}` | {ls} / {rs} | {lb} / {rb} | {verdict} |"


@figure("beyond.intact", ["docs/beyond.md"])
def beyond_intact(run):
    """The shipped turners' assays as shipped."""
    return [assay_row(run, g) for g in SHIPPED + TURNERS]


@figure("beyond.no_exchange", ["docs/beyond.md"])
def beyond_no_exchange(run):
    """The shipped turners with the diffusive products' exchange blocked."""
    return [assay_row(run, g, "perturbation.exchange=false") for g in SHIPPED + TURNERS]


@figure("beyond.surface_sensing", ["docs/beyond.md"])
def beyond_surface_sensing(run):
    """The shipped turners (evolved under full sensing) with only the outline cells sensing."""
    return [assay_row(run, g, "perturbation.sensing=surface") for g in SHIPPED + TURNERS]


@figure("beyond.products", ["docs/beyond.md"])
def beyond_products(run):
    """Per shipped turner, from `animat analyze`: its diffusive products, and how many rise
    (side > 0.9) and fall (side < -0.9) on the food's side."""
    rows = []
    for g in SHIPPED + TURNERS:
        with tempfile.TemporaryDirectory() as out:
            text = run("analyze", g, "--out", os.path.join(out, "a"))
        sides = [float(l.split()[5]) for l in text.splitlines()
                 if re.match(r"^\s+\d+(\s+\S+){6}$", l)]
        name = os.path.basename(g).removesuffix(".yaml")
        rises = sum(v > 0.9 for v in sides)
        falls = sum(v < -0.9 for v in sides)
        rows.append(f"| `{name}` | {len(sides)} | {rises} | {falls} |")
    return rows


@figure("beyond.surface_study", ["docs/beyond.md"])
def beyond_surface_study(run):
    """The runs evolved with only the outline sensing (kept in docs/beyond/surface/)."""
    root = os.path.join(run.root, SURFACE)
    runs = [f"{SURFACE}/{d}" for d in sorted(os.listdir(root))]
    table, count = summary_table(run, runs)
    return table + [f"**Chemotactic champions: {count}**"]


@figure("readme.timings", ["README.md", "docs/reproduction.md"])
def readme_timings(run):
    """README's run times and reproduction.md's time of a paper generation, as
    docs/benchmarks.md measured them (its summary table; they are timings, re-measured by hand:
    this checks that the pages quote them as measured)."""
    text = open(os.path.join(run.root, "docs/benchmarks.md"), encoding="utf-8").read()
    a, b = re.search(r"^\| the embedded default \| 100 generations in 2 min (\d+) s and 2 min "
                     r"(\d+) s", text, re.M).groups()
    x, y = re.search(r"^\| one generation of the paper's setup \| (\S+)–(\S+) s for a "
                     r"population of 100", text, re.M).groups()
    return [f"2 min {a}–{b} s on 2 cores", f"one generation takes {x}–{y} s on 2 cores",
            f"a generation takes\n{x}-{y} s"]


def crossval_rows(out, title):
    """The rows of one table of `animat crossval`, by horizon."""
    block = out.split(title, 1)[1].split("\n\n", 1)[0].strip().splitlines()[1:]
    rows = {}
    for line in block:
        f = line.split()
        rows[int(f[0])] = {"cells": int(f[1]), "rms": float(f[3]), "a": float(f[4]),
                           "b": float(f[5]), "rel": f[6]}
    return rows


@figure("physics.crossval_embryo", ["docs/physics.md", "README.md"])
def crossval_embryo(run):
    """The embryo's cross-validation table, and the README's sentence on it."""
    rows = crossval_rows(run("crossval", "experiments/crossval_embryo.yaml"),
                         "scene embryo: native vs box2d")
    pct = lambda rel: minus(f"{float(rel.rstrip('%')):.1f}")
    needles = []
    for h in (100, 1000, 2000):
        r = rows[h]
        rms = f"{100 * r['rms']:.1g}"
        needles.append(f"| {h:,} | {r['cells']} | {rms} % | {r['a']:.3f} | {r['b']:.3f} | "
                       f"{pct(r['rel'])} % |")
    dev = max(abs(float(rows[h]["rel"].rstrip("%"))) for h in (1000, 2000))
    needles.append(f"agree on the centre of mass to {dev:.1f} % over\n2,000 steps")
    return needles


@figure("physics.crossval_embryo2d", ["docs/physics.md"])
def crossval_embryo2d(run):
    """The two-dimensional embryo's cross-validation table."""
    rows = crossval_rows(run("crossval", "experiments/crossval_embryo2d.yaml"),
                         "scene embryo2d: native vs box2d")
    needles = []
    for h in (100, 1000, 2000, 3000):
        r = rows[h]
        rel = minus(f"{float(r['rel'].rstrip('%')):.1f}")
        needles.append(f"| {h:,} | {r['cells']} | {100 * r['rms']:.3g} % | {r['a']:.3f} | "
                       f"{r['b']:.3f} | {rel} % |")
    return needles


@figure("physics.crossval_scenes", ["docs/physics.md"])
def crossval_scenes(run):
    """The pulsating and stiff scenes' cross-validation tables (all but the perturbation column)."""
    out = run("crossval", "experiments/crossval_pulsating.yaml", "experiments/crossval_stiff.yaml")
    needles = []
    for scene in ("pulsating", "stiff"):
        rows = crossval_rows(out, f"scene {scene}: native vs box2d")
        for h in (1, 10, 100, 1000):
            r = rows[h]
            com = lambda v: f"{v:.3g}" if v < 1 else f"{v:.4g}"
            rel = minus(f"{float(r['rel'].rstrip('%')):+.2g}").replace("+", "", 1 if h != 1000 else 0)
            rel = f"**{rel} %**" if h == 1000 else f"{rel} %"
            needles.append(f"| {h:,} | {100 * r['rms']:.2g} % | {com(r['a'])} | {com(r['b'])} | {rel} |")
    return needles


@figure("benchmarks.development_substeps", ["docs/benchmarks.md", "README.md"])
def development_substeps(run):
    """The development sub-step table (the embryo at 3 ... 32 development sub-steps against
    Box2D) and the README's summary of it."""
    needles = []
    rel = {}
    for n in (3, 4, 6, 8, 16, 32):
        out = run("crossval", "experiments/crossval_embryo.yaml", "--set",
                  f"physics.development_substeps={n}")
        block = out.split("scene embryo: native vs box2d", 1)[1].split("\n\n", 1)[0]
        rows = {int(l.split()[0]): l.split() for l in block.strip().splitlines()[1:]}
        cells = rows[100][1].split("/")[0]
        rel[n] = float(rows[1000][6].rstrip("%"))
        head = f"**{n}**" if n == 6 else f"{n}"
        needles.append(f"| {head} | {cells} | {float(rows[100][4]):.3f} | {float(rows[1000][4]):.3f} | ")
        needles.append(f" | {minus(f'{rel[n]:+.3g}')} % | {float(rows[3000][4]):.3f} |")
    needles.append(f"3 gives {minus(f'{rel[3]:.0f}')} % against Box2D")
    needles.append(f"and {minus(f'{rel[6]:.1f}')} %**")
    return needles


@figure("usage.replay_sizes", ["docs/usage.md"])
def replay_sizes(run):
    """The sizes of three replay pages."""
    needles = []
    with tempfile.TemporaryDirectory() as tmp:
        page = os.path.join(tmp, "r.html")
        for genome, extra in (("chemotactic_seed6", []), ("chemotactic_seed2", []),
                              ("embryo_1015", ["--experiment", "experiments/paper_chemotaxis.yaml"])):
            out = run("replay", f"experiments/genomes/{genome}.yaml", *extra, "--html", page)
            m = re.search(r"\((\S+ MB), \d+ phases, (\d+) frames", out)
            needles.append(f"{m.group(1)}\n(" if genome == "embryo_1015" else f"{m.group(1)} (")
            needles[-1] += f"{int(m.group(2)):,} frames"
    return needles


def subcommands(help_text):
    """The names listed under "Subcommands:" in a CLI11 help text."""
    if "Subcommands:" not in help_text:
        return []
    block = help_text.split("Subcommands:", 1)[1]
    return [line.split()[0] for line in block.splitlines() if line.startswith("  ") and line.split()]


def cli_reference(run):
    """docs/cli.md: every command's --help, as the binary prints it."""
    def helped(*cmd):
        return run(*cmd, "--help").replace(run.animat, "animat")
    out = ["# Command reference",
           "",
           "Every command and option as `animat COMMAND --help` prints it, generated from the",
           "binary (`python3 tests/docs/check_figures.py --animat build/animat --write-cli-reference`;",
           "`ctest -L docs` fails when it is out of date). [usage.md](usage.md) explains them.",
           ""]
    queue = [[]]
    while queue:
        cmd = queue.pop(0)
        text = helped(*cmd)
        out += [f"## animat {' '.join(cmd)}".rstrip(), "", "```", text.rstrip("\n"), "```", ""]
        queue += [cmd + [c] for c in subcommands(text)]
    return "\n".join(out)


@figure("usage.cli_reference", ["docs/cli.md"])
def cli_reference_figure(run):
    """The whole command reference, generated from the binary's help."""
    return [cli_reference(run)]


def check(fid, run, root):
    pages, fn = FIGURES[fid]
    text = {p: open(os.path.join(root, p), encoding="utf-8").read() for p in pages}
    missing = []
    for needle in fn(run):
        if not any(needle in t for t in text.values()):
            missing.append(needle)
    for m in missing:
        print(f"{fid}: not in {', '.join(pages)}: {m!r}")
    return not missing


def self_test(args):
    """An edited figure is caught: the embryo table with one digit changed must fail."""
    with tempfile.TemporaryDirectory() as tmp:
        for p in ("README.md", "docs/physics.md"):
            os.makedirs(os.path.dirname(os.path.join(tmp, p)), exist_ok=True)
            shutil.copy(os.path.join(args.root, p), os.path.join(tmp, p))
        page = os.path.join(tmp, "docs/physics.md")
        text = open(page, encoding="utf-8").read()
        edited = text.replace("| 1,000 | 32 | 0.004 % | 3.647 |", "| 1,000 | 32 | 0.004 % | 3.648 |")
        if edited == text:
            print("self-test: the figure to edit is not in docs/physics.md")
            return False
        open(page, "w", encoding="utf-8").write(edited)
        run = Runner(args.animat, args.root)
        if check("physics.crossval_embryo", run, tmp):
            print("self-test: an edited figure passed")
            return False
    print("self-test: an edited figure is caught")
    return True


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--animat", required=True)
    ap.add_argument("--root", default=os.path.dirname(os.path.dirname(os.path.dirname(
        os.path.abspath(__file__)))))
    ap.add_argument("--only")
    ap.add_argument("--list", action="store_true")
    ap.add_argument("--self-test", action="store_true")
    ap.add_argument("--write-cli-reference", action="store_true",
                    help="write docs/cli.md from the binary's help")
    args = ap.parse_args()
    args.animat = os.path.abspath(args.animat)
    if args.list:
        print("\n".join(FIGURES))
        return 0
    if args.self_test:
        return 0 if self_test(args) else 1
    if args.write_cli_reference:
        with open(os.path.join(args.root, "docs/cli.md"), "w", encoding="utf-8") as f:
            f.write(cli_reference(Runner(args.animat, args.root)))
        return 0
    ids = [args.only] if args.only else list(FIGURES)
    run = Runner(args.animat, args.root)
    ok = all([check(fid, run, args.root) for fid in ids])
    print("all figures hold" if ok else "figures that do not hold: see above")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
