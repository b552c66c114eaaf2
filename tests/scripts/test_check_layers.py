#!/usr/bin/env python3
"""scripts/check_layers.py on small trees built here: it passes a tree whose
includes point down, and fails, naming file and line, on an include that
points back up, on the runtime including the compiler, on a cycle between
folders and on a folder that belongs to no layer."""

import os
import subprocess
import sys
import tempfile
import unittest

CHECKER = os.path.join(sys.argv.pop(1), "scripts", "check_layers.py")


def run_on(files):
    with tempfile.TemporaryDirectory() as root:
        for path, text in files.items():
            os.makedirs(os.path.join(root, os.path.dirname(path)), exist_ok=True)
            with open(os.path.join(root, path), "w") as file:
                file.write(text)
        result = subprocess.run([sys.executable, CHECKER, root], capture_output=True, text=True)
        return result.returncode, result.stderr


CLEAN = {
    "compiler/ir/expr_graph.h": '#pragma once\n#include "cdpm/check.h"\n',
    "include/cdpm/check.h": "#pragma once\n",
    "compiler/analysis/analyse.cpp": '#include "compiler/ir/expr_graph.h"\n#include <vector>\n',
    "compiler/codegen/plan.cpp": '#include "compiler/analysis/analyse.h"\n#include "runtime/model/compiled_model.h"\n',
    "compiler/analysis/analyse.h": "#pragma once\n",
    "runtime/model/compiled_model.h": '#pragma once\n#include "cdpm/check.h"\n',
}


class CheckLayersTest(unittest.TestCase):
    def assert_refused(self, added, *expected):
        """The clean tree with `added` files fails, and its report holds every `expected` text."""
        status, errors = run_on({**CLEAN, **added})
        self.assertEqual(status, 1, errors)
        for text in expected:
            self.assertIn(text, errors)

    def test_a_tree_whose_includes_point_down_passes(self):
        status, errors = run_on(CLEAN)
        self.assertEqual(status, 0, errors)

    def test_an_include_back_up_the_pipeline_fails_at_its_line(self):
        self.assert_refused(
            {"compiler/analysis/analyse.cpp": CLEAN["compiler/analysis/analyse.cpp"] + '#include "compiler/codegen/plan.h"\n',
             "compiler/codegen/plan.h": "#pragma once\n"},
            "compiler/analysis/analyse.cpp:3: error: includes 'compiler/codegen/plan.h'",
            "must not include compiler/codegen")

    def test_the_runtime_including_the_compiler_fails(self):
        self.assert_refused({"runtime/output/csv.cpp": '#include "compiler/ir/expr_graph.h"\n'},
                            "runtime/output/csv.cpp:1: error", "never includes the compiler")

    def test_a_cycle_between_subfolders_of_one_stage_fails(self):
        self.assert_refused(
            {"compiler/diagnostics/engine.h": '#include "compiler/diagnostics/kinds/parse.h"\n',
             "compiler/diagnostics/kinds/parse.h": '#include "compiler/diagnostics/engine.h"\n'},
            "cycle: compiler/diagnostics -> compiler/diagnostics/kinds -> compiler/diagnostics")

    def test_a_folder_outside_every_layer_fails(self):
        self.assert_refused({"compiler/events/zero_crossing.cpp": "int x;\n"},
                            "compiler/events/zero_crossing.cpp: error: this folder belongs to no layer")

    def test_public_headers_include_nothing_of_the_tree(self):
        self.assert_refused({"include/cdpm/check.h": '#include "runtime/model/compiled_model.h"\n'},
                            "include/cdpm/check.h:1: error")


if __name__ == "__main__":
    unittest.main()
