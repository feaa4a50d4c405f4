"""Options that take several values take them both ways, `--opt A B` and `--opt A --opt B`
(argparse extend), in every command (issue 20, item 11: `mmd --lambda 1 --lambda 2` kept only
2, `curves --y A B` was rejected)."""
import pytest

from pyrocrack import cli


@pytest.mark.parametrize("grouped, repeated, dest, want", [
    (["mmd", "--lambda", "1", "2"], ["mmd", "--lambda", "1", "--lambda", "2"], "lam", [1.0, 2.0]),
    (["mmd", "--thickness", "0.1", "0.3"], ["mmd", "--thickness", "0.1", "--thickness", "0.3"],
     "thickness", [0.1, 0.3]),
    (["mmd", "--outer-thickness", "0.2", "0.4"],
     ["mmd", "--outer-thickness", "0.2", "--outer-thickness", "0.4"], "outer_thickness",
     [0.2, 0.4]),
    (["curves", "e", "--y", "A", "B"], ["curves", "e", "--y", "A", "--y", "B"], "y", ["A", "B"]),
    (["curves", "e", "f", "--y", "A", "--label", "a", "b"],
     ["curves", "e", "f", "--y", "A", "--label", "a", "--label", "b"], "label", ["a", "b"]),
    (["average", "e", "--x", "eps", "--y", "A", "B"],
     ["average", "e", "--x", "eps", "--y", "A", "--y", "B"], "y", ["A", "B"]),
    (["ensemble", "deck", "--var", "nx=200", "ny=10"],
     ["ensemble", "deck", "--var", "nx=200", "--var", "ny=10"], "var", ["nx=200", "ny=10"]),
])
def test_several_values_both_ways(grouped, repeated, dest, want):
    parser = cli.build_parser()
    for argv in (grouped, repeated):
        assert getattr(parser.parse_args(argv), dest) == want, argv


def test_mmd_thickness_default_is_not_extended():
    """a default list would be extended by the user's values: the default is filled in later"""
    args = cli.build_parser().parse_args(["mmd", "--thickness", "0.2"])
    assert args.thickness == [0.2]
    assert cli.build_parser().parse_args(["mmd"]).thickness is None
