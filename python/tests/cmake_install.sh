#!/usr/bin/env bash
# `cmake --install` of the build into a new prefix: the package lands in
# ANIMAT_PYTHON_INSTALL_DIR with its plugins, imports from there (run from outside the source
# tree), evaluates a shipped genome, and dlopens no *.so of the folder above the package.
#   cmake_install.sh SOURCE_DIR BUILD_DIR PYTHON SITE_DIR
set -euo pipefail
src=$1 build=$2 python=$3 site=$4
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cmake --install "$build" --prefix "$tmp/prefix" --component python >/dev/null
packages=$tmp/prefix/$site
# A stray library beside the package: the module must not load it.
printf 'not a library' >"$packages/stray.so"
cd "$tmp"
PYTHONPATH=$packages "$python" - "$src" "$packages" <<'PY'
import pathlib, sys
import animat
src, packages = pathlib.Path(sys.argv[1]), pathlib.Path(sys.argv[2]).resolve()
package = pathlib.Path(animat.__file__).resolve().parent
assert package == packages / "animat", package
names = {(p["kind"], p["name"]) for p in animat.plugins()}
assert {("backend", "native"), ("backend", "box2d"), ("task", "chemotaxis")} <= names, names
assert all(p["file"] is None for p in animat.plugins())  # the first-party parts are built in
assert not any("stray" in s for s in animat.skipped_plugins()), animat.skipped_plugins()
assert animat.skipped_plugins() == [], animat.skipped_plugins()
g = animat.load_genome(src / "experiments/genomes/chemotactic_seed6.yaml")
e = animat.load_experiment(src / "experiments/chemotaxis_any_shape.yaml")
assert animat.evaluate(g, e).fitness == g.recorded_fitness
print(f"installed: {package}, {len(names)} plugins, fitness as recorded")
PY
