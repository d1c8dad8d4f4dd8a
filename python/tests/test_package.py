#!/usr/bin/env python3
"""The package around the extension (ctest -L python): its stubs and text signatures, the
ImportError without numpy, and where its plugins come from."""

import ast
import inspect
import os
import pathlib
import shutil
import subprocess
import sys
import tempfile
import unittest

import animat

PACKAGE = pathlib.Path(animat.__file__).resolve().parent


def stub_functions():
    tree = ast.parse((PACKAGE / "__init__.pyi").read_text())
    functions = {n.name: [a.arg for a in n.args.args] for n in tree.body
                 if isinstance(n, ast.FunctionDef)}
    names = set(functions)
    for n in tree.body:
        if isinstance(n, ast.ClassDef):
            names.add(n.name)
        elif isinstance(n, ast.AnnAssign):
            names.add(n.target.id)
    return functions, names


class Stubs(unittest.TestCase):
    def test_the_stubs_name_every_public_name_and_only_those(self):
        _, names = stub_functions()
        public = {n for n in dir(animat) if not n.startswith("_")} | {"__version__"}
        self.assertEqual(names, public)
        self.assertTrue((PACKAGE / "py.typed").exists())

    def test_inspect_signature_gives_the_stubs_parameters(self):
        functions, _ = stub_functions()
        self.assertIn("evaluate_many", functions)
        for name, parameters in functions.items():
            with self.subTest(function=name):
                signature = inspect.signature(getattr(animat, name))
                self.assertEqual(list(signature.parameters), parameters)
        assay = inspect.signature(animat.assay).parameters
        self.assertEqual(assay["forage_tests"].default, 4)
        self.assertIsNone(assay["eval_seed"].default)

    def test_classes_belong_to_the_package(self):
        self.assertEqual(animat.Genome.__module__, "animat")


class Import(unittest.TestCase):
    def test_without_numpy_the_import_says_what_to_install(self):
        code = "import sys; sys.modules['numpy'] = None; import animat"
        r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
        self.assertNotEqual(r.returncode, 0)
        last = r.stderr.strip().splitlines()[-1]
        self.assertTrue(last.startswith("ImportError: animat needs numpy"), last)
        self.assertIn("python3-numpy", last)
        self.assertIn(animat.BUILT_FOR, last)

    def test_without_an_extension_for_this_interpreter_the_import_names_the_builds(self):
        with tempfile.TemporaryDirectory() as tmp:
            alone = pathlib.Path(tmp) / "animat"
            alone.mkdir()
            shutil.copy(PACKAGE / "__init__.py", alone)
            r = subprocess.run([sys.executable, "-c", "import animat"], capture_output=True,
                               text=True, env={**os.environ, "PYTHONPATH": tmp}, cwd=tmp)
        last = r.stderr.strip().splitlines()[-1]
        self.assertTrue(last.startswith(f"ImportError: animat was built for {animat.BUILT_FOR}"),
                        last)
        self.assertIn("finds no extension for it", last)


class Plugins(unittest.TestCase):
    def test_the_first_party_parts_are_built_in(self):
        built_in = {(p["kind"], p["name"]) for p in animat.plugins() if p["file"] is None}
        self.assertEqual(built_in, {("backend", "native"), ("backend", "box2d"),
                                    ("controller", "grn"), ("controller", "waveform"),
                                    ("task", "chemotaxis"), ("task", "locomotion")})


if __name__ == "__main__":
    unittest.main()
