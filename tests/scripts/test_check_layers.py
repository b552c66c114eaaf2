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
    def test_a_tree_whose_includes_point_down_passes(self):
        status, errors = run_on(CLEAN)
        self.assertEqual(status, 0, errors)

    def test_an_include_back_up_the_pipeline_fails_at_its_line(self):
        tree = dict(CLEAN)
        tree["compiler/analysis/analyse.cpp"] += '#include "compiler/codegen/plan.h"\n'
        tree["compiler/codegen/plan.h"] = "#pragma once\n"
        status, errors = run_on(tree)
        self.assertEqual(status, 1)
        self.assertIn("compiler/analysis/analyse.cpp:3: error: includes 'compiler/codegen/plan.h'", errors)
        self.assertIn("must not include compiler/codegen", errors)

    def test_the_runtime_including_the_compiler_fails(self):
        tree = dict(CLEAN)
        tree["runtime/output/csv.cpp"] = '#include "compiler/ir/expr_graph.h"\n'
        status, errors = run_on(tree)
        self.assertEqual(status, 1)
        self.assertIn("runtime/output/csv.cpp:1: error", errors)
        self.assertIn("never includes the compiler", errors)

    def test_a_cycle_between_subfolders_of_one_stage_fails(self):
        tree = dict(CLEAN)
        tree["compiler/diagnostics/engine.h"] = '#include "compiler/diagnostics/kinds/parse.h"\n'
        tree["compiler/diagnostics/kinds/parse.h"] = '#include "compiler/diagnostics/engine.h"\n'
        status, errors = run_on(tree)
        self.assertEqual(status, 1)
        self.assertIn("cycle: compiler/diagnostics -> compiler/diagnostics/kinds -> compiler/diagnostics", errors)

    def test_a_folder_outside_every_layer_fails(self):
        tree = dict(CLEAN)
        tree["compiler/events/zero_crossing.cpp"] = "int x;\n"
        status, errors = run_on(tree)
        self.assertEqual(status, 1)
        self.assertIn("compiler/events/zero_crossing.cpp: error: this folder belongs to no layer", errors)

    def test_public_headers_include_nothing_of_the_tree(self):
        tree = dict(CLEAN)
        tree["include/cdpm/check.h"] = '#include "runtime/model/compiled_model.h"\n'
        status, errors = run_on(tree)
        self.assertEqual(status, 1)
        self.assertIn("include/cdpm/check.h:1: error", errors)


if __name__ == "__main__":
    unittest.main()
