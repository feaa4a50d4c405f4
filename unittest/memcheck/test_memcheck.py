"""valgrind memcheck on a deck with all three styles (examples/notched: spring/weibull with
breaking, fix gear, compute crack/cluster): no error from the package.

An error is the package's when a frame of its stack lies in pyrocrackplugin.so or
pyrocrackstyles.so, or is a function of the package's classes or of its LAMMPS-free headers
(which is how it is told inside a LAMMPS with the styles compiled in). Open MPI and LAMMPS report leaks of their own at start-up and exit (33 on
this machine); those are not counted, and neither are one-off allocations of the dynamic loader's
initialisers (_dl_init) while the plugin is loaded, which belong to the libraries it pulls in.
Everything else — invalid reads and writes, uses of uninitialised values, leaks of memory the
package allocated — fails the test with the stack printed.

usage: test_memcheck.py LMP_BINARY PLUGIN_DIR|none DECK   (none: the styles are compiled in)
"""
import os
import pathlib
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET

OURS = ("pyrocrackplugin.so", "pyrocrackstyles.so")
OUR_FUNCTIONS = ("LAMMPS_NS::BondSpringWeibull::", "LAMMPS_NS::FixGear::",
                 "LAMMPS_NS::ComputeCrackCluster::", "pyrocrack::")


def frames(error):
    return [(f.findtext("fn") or "?", f.findtext("obj") or "")
            for f in error.find("stack").findall("frame")]


def is_ours(error):
    stack = frames(error)
    if not any(obj.endswith(OURS) or fn.startswith(OUR_FUNCTIONS) for fn, obj in stack):
        return False
    load_time = any(fn == "_dl_init" for fn, _ in stack)
    return not (error.findtext("kind").startswith("Leak_") and load_time)


def describe(error):
    what = error.findtext("what") or error.find("xwhat").findtext("text")
    lines = [f"{error.findtext('kind')}: {what}"]
    lines += [f"    {fn} ({obj.rsplit('/', 1)[-1]})" for fn, obj in frames(error)[:12]]
    return "\n".join(lines)


def main():
    lmp, plugin_dir, deck = sys.argv[1:4]
    with tempfile.TemporaryDirectory() as work:
        report = pathlib.Path(work) / "memcheck.xml"
        env = dict(os.environ, LAMMPS_PLUGIN_PATH="" if plugin_dir == "none" else plugin_dir)
        run = subprocess.run(["valgrind", "--xml=yes", f"--xml-file={report}",
                              "--leak-check=full", "--keep-debuginfo=yes", lmp, "-in", str(pathlib.Path(deck).resolve()),
                              "-log", "none", "-screen", "none", "-nocite"],
                             cwd=work, env=env, capture_output=True,
                             text=True)
        if run.returncode != 0:
            print(run.stdout[-2000:], run.stderr[-2000:])
            print("FAIL: the deck did not run under valgrind")
            return 1
        errors = ET.parse(report).getroot().findall("error")
    ours = [e for e in errors if is_ours(e)]
    for error in ours:
        print(describe(error))
    print(f"{len(errors)} valgrind reports, {len(ours)} from the package")
    return 1 if ours else 0


if __name__ == "__main__":
    sys.exit(main())
