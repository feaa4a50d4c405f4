"""The layout of tools/pyrocrack (issue 20, item 20): imports run one way only,
io <- runs <- analysis <- theory <- plot <- cli, and only plot (and cli's choice of the backend)
imports matplotlib. Read from the modules' source with ast, so an import inside a function
counts too."""
import ast
import pathlib
import re

PACKAGE = pathlib.Path(__file__).resolve().parents[1] / "pyrocrack"

# the layers, lowest first: a module may import from its own layer and those below it. The
# package itself (pyrocrack/__init__.py: InputError, __version__) is below them all.
LAYERS = ["io", "runs", "analysis", "theory", "plot", "cli"]
PLOTTING = {"plot", "cli"}       # cli chooses the backend (matplotlib.use), plot draws
# the tests' oracles (tools/tests/oracles), which the package does not ship
TESTS_ONLY = {"oracles", "tests", "conftest"}
ORACLES = pathlib.Path(__file__).resolve().parent / "oracles"


def modules(root=PACKAGE):
    """{dotted name: path} of every module of the package."""
    found = {}
    for path in sorted(root.rglob("*.py")):
        parts = list(path.relative_to(root.parent).with_suffix("").parts)
        if parts[-1] == "__init__":
            parts.pop()
        found[".".join(parts)] = path
    return found


def layer_of(name):
    """The layer of a dotted module name of the package ("pyrocrack" itself: None, the base);
    "__main__" is the command line's."""
    parts = name.split(".")
    if len(parts) == 1:
        return None
    first = "cli" if parts[1] == "__main__" else parts[1]
    return first if first in LAYERS else "(in no layer)"


def imports(name, path, known):
    """The (line, imported module) of a module: the package's modules by their dotted names
    (`from . import x` names pyrocrack.x when that is a module), others by their top name."""
    package = name if path.name == "__init__.py" else name.rpartition(".")[0]
    found = []
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"), str(path))):
        if isinstance(node, ast.Import):
            found += [(node.lineno, alias.name) for alias in node.names]
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = package.split(".")
                base = base[:len(base) - node.level + 1]
                source = ".".join(base + ([node.module] if node.module else []))
            else:
                source = node.module
            for alias in node.names:
                child = f"{source}.{alias.name}"
                found.append((node.lineno, child if child in known else source))
    return found


def violations(root=PACKAGE):
    """Lines naming each import against the direction, each module in no layer, and each
    import of matplotlib outside plot and cli."""
    known = modules(root)
    wrong = []
    for name, path in known.items():
        mine = layer_of(name)
        where = path.relative_to(root.parent)
        if mine == "(in no layer)":
            wrong.append(f"{where}: in no layer (one of {', '.join(LAYERS)})")
        for line, target in imports(name, path, known):
            if target.split(".")[0] == "matplotlib" and mine not in PLOTTING:
                wrong.append(f"{where}:{line}: imports {target} (only plot draws)")
            if target.split(".")[0] in TESTS_ONLY:
                wrong.append(f"{where}:{line}: imports {target}, the tests' own (issue 28)")
            if target.split(".")[0] != "pyrocrack" or mine == "(in no layer)":
                continue
            theirs = layer_of(target)
            if theirs is None or theirs == "(in no layer)":
                continue
            if mine is None or LAYERS.index(theirs) > LAYERS.index(mine):
                wrong.append(f"{where}:{line}: {mine or 'the package'} imports {target} "
                             f"({theirs})")
    return wrong


def test_imports_run_one_way():
    assert violations() == []


def test_the_oracles_live_with_the_tests():
    """issue 28, item 3: the independent references of the computes and the Python-built scenes
    are the tests' (tools/tests/oracles), not the package's, and no module of the package
    imports them (the check sees such an import: test_the_check_sees_a_wrong_import)."""
    shipped = {path.stem for path in PACKAGE.rglob("*.py")}
    assert {"crack_reference", "scenes"} <= {path.stem for path in ORACLES.glob("*.py")}
    assert not shipped & {"crack_reference", "scenes"}
    for name in ("deck_scene", "deck_laws", "write_spring_frame", "crack_analysis"):
        assert not any(f"def {name}(" in path.read_text(encoding="utf-8")
                       for path in PACKAGE.rglob("*.py")), name


def test_every_layer_is_there():
    """The layers exist, so that the test above does not pass on an empty package."""
    known = modules()
    assert {layer_of(n) for n in known} >= set(LAYERS)
    assert "pyrocrack.cli" in known and "pyrocrack.__main__" in known


def test_the_check_sees_a_wrong_import(tmp_path):
    """The check itself: an io module importing analysis, analysis importing matplotlib or
    plot, a module outside the layers, and a relative import from the package's top."""
    root = tmp_path / "pyrocrack"
    for folder in ("io", "analysis", "plot"):
        (root / folder).mkdir(parents=True)
        (root / folder / "__init__.py").write_text("")
    (root / "__init__.py").write_text("class InputError(Exception):\n    pass\n")
    (root / "io" / "dump.py").write_text("from .. import InputError\n\n\ndef f():\n"
                                         "    from ..analysis import cuts\n")
    (root / "analysis" / "cuts.py").write_text("import matplotlib\nfrom ..plot import snapshot\n"
                                               "from ..io import dump\n"
                                               "from oracles import crack_reference\n")
    (root / "plot" / "snapshot.py").write_text("from matplotlib.figure import Figure\n"
                                               "from ..analysis import cuts\n")
    (root / "curves.py").write_text("from .io import dump\nimport matplotlib.figure\n")
    found = violations(root)
    assert found == ["pyrocrack/analysis/cuts.py:1: imports matplotlib (only plot draws)",
                     "pyrocrack/analysis/cuts.py:2: analysis imports pyrocrack.plot.snapshot "
                     "(plot)",
                     "pyrocrack/analysis/cuts.py:4: imports oracles, the tests' own (issue 28)",
                     "pyrocrack/curves.py: in no layer (one of io, runs, analysis, theory, plot, "
                     "cli)",
                     "pyrocrack/curves.py:2: imports matplotlib.figure (only plot draws)",
                     "pyrocrack/io/dump.py:5: io imports pyrocrack.analysis.cuts (analysis)"]


def expand_braces(text):
    """`log.x-{1,2}.g++.1` -> `log.x-1.g++.1 log.x-2.g++.1` (the shell's brace expansion)."""
    while True:
        match = re.search(r"(\S*?)\{([^{}]*)\}(\S*)", text)
        if not match:
            return text
        words = " ".join(match.group(1) + part + match.group(3) for part in match.group(2).split(","))
        text = text[:match.start()] + words + text[match.end():]


def test_every_example_folder_has_its_readme_naming_its_logs():
    """issue 28, item 13: each example folder its README, with the reference logs it holds."""
    examples = pathlib.Path(__file__).resolve().parents[2] / "examples"
    for folder in sorted(p for p in examples.iterdir() if p.is_dir()):
        readme = folder / "README.md"
        assert readme.is_file(), f"{folder.name}: no README.md"
        text = readme.read_text()
        assert text.startswith(f"# examples/{folder.name}\n") and "**Run:**" in text, folder.name
        named = expand_braces(text)
        for log in sorted(folder.glob("log.*.g++.*")):
            assert log.name in named, f"{folder.name}/README.md does not name its log {log.name}"


def test_the_suite_writes_no_bytecode_into_the_checkout(tmp_path):
    """issue 28, item 3: test_curves' pipeline wrote __pycache__ into tools/pyrocrack, and the
    study scripts' pyrocrack, started with the test's environment, still did. The suite's
    modules are imported without bytecode, and a program started with the test's environment
    (as test_studies starts the scripts) writes none: here a copy of the package imported in a
    subprocess leaves no __pycache__ in the copy."""
    import os
    import shutil
    import subprocess
    import sys
    assert sys.dont_write_bytecode
    copy = tmp_path / "pyrocrack"
    shutil.copytree(PACKAGE, copy, ignore=shutil.ignore_patterns("__pycache__"))
    subprocess.run([sys.executable, "-c", "import pyrocrack.cli, pyrocrack.plot.snapshot"],
                   cwd=tmp_path, env=dict(os.environ, PYTHONPATH=str(tmp_path)), check=True)
    assert not list(copy.rglob("__pycache__")) and not list(copy.rglob("*.pyc"))
