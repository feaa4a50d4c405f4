"""The figure files the commands write: checked before the work starts, so that a mistyped
extension or folder does not end a long run in a traceback (issue 28, item 9)."""
import pathlib

from .. import InputError


def image_formats():
    """The file extensions matplotlib writes (png, pdf, svg, ...), sorted."""
    from matplotlib.backend_bases import FigureCanvasBase
    return sorted(FigureCanvasBase.get_supported_filetypes())


def check_image(path, option):
    """InputError unless matplotlib can write `path` (given with `option`, e.g. --png): its
    extension names one of matplotlib's formats (without one, matplotlib would write
    PATH.png, not PATH), and its folder exists."""
    path = pathlib.Path(path)
    formats = image_formats()
    extension = path.suffix[1:].lower()
    if not extension:
        raise InputError(f"{option} {path}: no file extension (one of {', '.join(formats)})")
    if extension not in formats:
        raise InputError(f"{option} {path}: matplotlib does not write .{extension} files (it "
                         f"writes {', '.join(formats)})")
    folder = path.parent
    if not folder.is_dir():
        raise InputError(f"{option} {path}: no folder {folder}")
