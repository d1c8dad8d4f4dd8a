#!/usr/bin/env bash
# `pip install --no-build-isolation --no-index` of the source tree into a new venv with the
# system's site packages (Debian's numpy, setuptools, wheel), as docs/python.md says, then a
# shipped genome evaluated from a folder outside the source tree by that venv's python.
#   pip_install.sh SOURCE_DIR BUILD_DIR PYTHON
# BUILD_DIR, configured already, is the build pip drives (ANIMAT_BUILD_DIR): only what changed
# is rebuilt. Nothing is downloaded (--no-index).
set -euo pipefail
src=$1 build=$2 python=$3
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
unset PYTHONPATH
"$python" -m venv --system-site-packages "$tmp/venv"
ANIMAT_BUILD_DIR=$build "$tmp/venv/bin/python" -m pip install --no-build-isolation --no-index \
  --quiet "$src"
cd "$tmp"
"$tmp/venv/bin/python" - "$src" "$tmp/venv" <<'PY'
import pathlib, sys
import animat
src, venv = pathlib.Path(sys.argv[1]), pathlib.Path(sys.argv[2]).resolve()
package = pathlib.Path(animat.__file__).resolve().parent
assert venv in package.parents, package
g = animat.load_genome(src / "experiments/genomes/chemotactic_seed6.yaml")
e = animat.load_experiment(src / "experiments/chemotaxis_any_shape.yaml")
ev = animat.evaluate(g, e)
assert ev.fitness == g.recorded_fitness, (ev.fitness, g.recorded_fitness)
assert all(p["file"] is None for p in animat.plugins())  # the first-party parts are built in
assert (package / "__init__.pyi").exists() and (package / "py.typed").exists()
print(f"animat {animat.__version__} from {package}: fitness {ev.fitness!r}, as recorded")
PY
