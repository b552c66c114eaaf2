#!/usr/bin/env python3
"""Fails on an #include that points back up the pipeline, and on a cycle
between folders.

The build already refuses a header of a stage that a target does not link
(cmake/CdpmLayers.cmake); this check refuses the links themselves when they
go the wrong way. Each layer below may include only layers of a lower rank
and itself; runtime layers never include compiler layers; and the folders,
subfolders included, form no cycle. A file outside every layer, or a folder
of sources that no layer covers, is an error too, so a new stage must be
placed here before it builds in CI.

usage: scripts/check_layers.py [ROOT]   (ROOT: the repository, by default this script's)
"""

import os
import re
import sys

# rank, folder, what it is. A folder covers its subfolders.
LAYERS = [
    (0, "include/cdpm", "public headers"),
    (1, "runtime/model", "the CompiledModel seam that the compiler fills and the runtime runs"),
    (1, "runtime/catalogue", "the algorithm catalogue: names, kinds, properties, defaults"),
    (1, "runtime/refusal", "how the runtime refuses a request: a kind and its values"),
    (2, "compiler/diagnostics", "the diagnostics registry, engine and renderers"),
    (3, "grammar", "the PEGTL grammar"),
    (4, "compiler/ast", "the syntax tree"),
    (5, "compiler/parse", "text to syntax tree"),
    (6, "compiler/ir", "flat models and the expression graph"),
    (7, "compiler/symbolic", "simplification and differentiation on the expression graph"),
    (8, "compiler/sema", "syntax tree to flat models"),
    (9, "compiler/analysis", "loops, classification, DAE checks, SolverType forms"),
    (10, "compiler/codegen", "model plan and LLVM IR"),
    (11, "compiler/jit", "LLVM IR to native code and a CompiledModel"),
    (12, "runtime/integrators", "the integration algorithms"),
    (13, "runtime/manager", "the SimulatorManager"),
    (14, "runtime/output", "CSV, plots, progress"),
    (14, "runtime/system", "a system of applications: threads, MPI, the exchange at synchronisation instants"),
    (15, "compiler/link", "an application linked to its compiled models, and run"),
    (16, "compiler/driver", "the cdpm program"),
]

SOURCE_TOP = ("include", "compiler", "runtime", "grammar", "python")
SOURCE_SUFFIXES = (".h", ".hpp", ".cpp", ".cc", ".c", ".def")
INCLUDE = re.compile(r'^\s*#\s*include\s*"([^"]+)"')


def layer_of(path):
    """The (rank, folder) of the longest layer folder that holds `path`."""
    best = None
    for rank, folder, _ in LAYERS:
        if path == folder or path.startswith(folder + "/"):
            if best is None or len(folder) > len(best[1]):
                best = (rank, folder)
    return best


def source_files(root):
    for top in SOURCE_TOP:
        for directory, subdirectories, files in os.walk(os.path.join(root, top)):
            subdirectories.sort()
            for name in sorted(files):
                if name.endswith(SOURCE_SUFFIXES):
                    yield os.path.relpath(os.path.join(directory, name), root).replace(os.sep, "/")


def includes(root, path):
    with open(os.path.join(root, path), encoding="utf-8", errors="replace") as file:
        for number, line in enumerate(file, 1):
            match = INCLUDE.match(line)
            if match:
                yield number, match.group(1)


def resolve(root, path, target):
    """The repository path an #include "target" names, or None for a header outside the tree."""
    beside = os.path.normpath(os.path.join(os.path.dirname(path), target)).replace(os.sep, "/")
    if os.path.isfile(os.path.join(root, beside)):
        return beside
    for base in ("", "include/"):
        candidate = base + target
        if os.path.isfile(os.path.join(root, candidate)):
            return candidate
    return None


def find_cycle(edges):
    """One cycle of the folder graph as a list of folders, or None."""
    state = {}
    for start in sorted(edges):
        if start in state:
            continue
        stack = [(start, iter(sorted(edges[start])))]
        state[start] = "open"
        path = [start]
        while stack:
            node, successors = stack[-1]
            advanced = False
            for successor in successors:
                if state.get(successor) == "open":
                    return path[path.index(successor):] + [successor]
                if successor not in state:
                    state[successor] = "open"
                    path.append(successor)
                    stack.append((successor, iter(sorted(edges.get(successor, ())))))
                    advanced = True
                    break
            if not advanced:
                state[node] = "done"
                path.pop()
                stack.pop()
    return None


def check(root):
    problems = []
    edges = {}
    for path in source_files(root):
        source = layer_of(path)
        if source is None:
            problems.append(f"{path}: error: this folder belongs to no layer; add it to LAYERS in scripts/check_layers.py")
            continue
        for number, target in includes(root, path):
            header = resolve(root, path, target)
            if header is None:
                continue
            included = layer_of(header)
            where = f"{path}:{number}: error: "
            if included is None:
                problems.append(where + f"includes '{header}', which belongs to no layer")
                continue
            from_folder, to_folder = os.path.dirname(path), os.path.dirname(header)
            if from_folder != to_folder:
                edges.setdefault(from_folder, set()).add(to_folder)
            if included[1] == source[1]:
                continue
            if source[1].startswith("runtime/") and included[1].startswith("compiler/"):
                problems.append(where + f"includes '{header}': the runtime ({source[1]}) never includes the compiler "
                                f"({included[1]}); it knows a model only through runtime/model")
            elif included[0] >= source[0]:
                later = "a later stage" if included[0] > source[0] else "a stage of the same rank"
                problems.append(where + f"includes '{header}': {source[1]} (rank {source[0]}) must not include "
                                f"{included[1]} (rank {included[0]}), {later} of the pipeline; move what both need "
                                f"down to a lower layer")
    cycle = find_cycle(edges)
    if cycle:
        problems.append("error: the folders include each other in a cycle: " + " -> ".join(cycle))
    return problems


def main():
    root = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")
    problems = check(os.path.abspath(root))
    for problem in problems:
        print(problem, file=sys.stderr)
    if problems:
        print(f"check_layers: {len(problems)} problem(s); the order is in scripts/check_layers.py and "
              f"docs/architecture.md", file=sys.stderr)
        return 1
    print("check_layers: every include points down the pipeline, and no folders include each other in a cycle")
    return 0


if __name__ == "__main__":
    sys.exit(main())
