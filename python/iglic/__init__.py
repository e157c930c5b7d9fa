"""iglic: Trinkle and Paul's Initial Grasp Liftability Chart, from Python.

classify(psi1, psi2, ratio, tg_ratio=None)   grasps as numpy arrays -> dict of arrays
analyze(objects)                             objects (dicts, or a file) -> records
chart(path, ...)                             the chart's curves -> a PNG, SVG or PDF file
plot(path, psi1, psi2, ratio, ...)           grasps on the chart -> a PNG, SVG or PDF file

The values, outcomes, messages and chart bytes are those of the iglic command line, computed
by the same C++ (the extension module iglic._iglic). Angles are radians. docs/python.md in
the project is the reference.
"""

from __future__ import annotations  # the annotations are for help() and inspect: text

import json
import math
import numbers
import os
from collections.abc import Mapping, Sequence

import numpy as np
from numpy.typing import ArrayLike

from ._iglic import (
    ANALYSIS_FIELDS,
    CLASSIFY_FIELDS,
    DEFAULT_RATIOS,
    NEAR_VERTEX_FRACTION,
    OUTCOMES,
    __version__,
)
from . import _iglic

__all__ = [
    "ANALYSIS_FIELDS",
    "CLASSIFY_FIELDS",
    "DEFAULT_RATIOS",
    "NEAR_VERTEX_FRACTION",
    "OUTCOMES",
    "analyze",
    "chart",
    "classify",
    "plot",
]

# How messages name objects given as dicts: the JSON document analyze reads them from.
_OBJECTS_SOURCE = "objects"


# The names of classify's inputs, in order; only the last may be unknown.
_GRASP_INPUTS = ("psi1", "psi2", "ratio", "tg_ratio")
# numpy's dtype kinds that hold real numbers: bool, signed and unsigned integers, floats.
_NUMBER_KINDS = "biuf"
# The CLI's --tg-ratio may be blank; the other inputs must be given.
_ONLY_TG_RATIO = "only tg_ratio may be unknown"


def _index_text(index):
    # An element's index as the native module writes it: `[2]`, `[1, 2]`, none for a scalar.
    return "[" + ", ".join(str(int(i)) for i in index) + "]" if len(index) else ""


def _refuse_dtype(name, dtype):
    raise ValueError(f"{name}: dtype {dtype} does not hold real numbers (give bool, integer "
                     f"or floating-point numbers, or an angle's or number's text)")


def _element_number(name, index, value, angle, unknown_allowed):
    """One element of an object or text array as a double, or None for unknown."""
    place = name + _index_text(index)
    if value is None or value is np.ma.masked:
        if unknown_allowed:
            return None
        what = "None" if value is None else "masked"
        raise ValueError(f"{place}: {what}: {_ONLY_TG_RATIO}")
    if isinstance(value, (str, np.str_)):
        try:
            return _iglic._read_number_text(str(value), angle)
        except ValueError as error:
            raise ValueError(f"{place}: {error}") from None
    if isinstance(value, (bool, np.bool_, numbers.Integral)) and not isinstance(value, np.timedelta64):
        try:
            return float(value)
        except OverflowError:
            raise ValueError(f"{place}: an integer of {len(str(abs(int(value))))} digits is "
                             f"out of the range of a finite double") from None
    if isinstance(value, (float, np.floating)):
        return float(value)
    if isinstance(value, numbers.Real) and not isinstance(value, (np.datetime64, np.timedelta64)):
        return float(value)  # fractions.Fraction, decimal.Decimal and the like
    kind = "an angle" if angle else "a number"
    raise ValueError(f"{place}: {value!r} ({type(value).__name__}) is not {kind}")


def _grasp_input(value, k):
    """classify's input k as the native module takes it: a float64 array (for tg_ratio a
    masked one where some are unknown), or None for an unknown tg_ratio. Refuses, naming the
    input (and the element), what is not a real number: masks and None but in tg_ratio,
    complex, dates, bytes and records."""
    name = _GRASP_INPUTS[k]
    angle = k < 2
    unknown_allowed = k == 3
    if value is None:
        if unknown_allowed:
            return None
        raise ValueError(f"{name}: None is not {'an angle' if angle else 'a number'}: "
                         f"{_ONLY_TG_RATIO}")
    mask = None
    if np.ma.isMaskedArray(value):
        mask = np.ma.getmaskarray(value)
        data = np.ma.getdata(value)
        if mask.any() and not unknown_allowed:
            first = np.unravel_index(int(np.flatnonzero(mask)[0]), mask.shape)
            raise ValueError(f"{name}{_index_text(first)}: masked: {_ONLY_TG_RATIO}")
        if not mask.any():
            mask = None
    else:
        try:
            data = np.asarray(value)
            if data.dtype.kind in "US" and not isinstance(value, (np.ndarray, str, bytes)):
                # A list that holds text: its elements as given, not numbers made text.
                data = np.asarray(value, dtype=object)
        except (ValueError, TypeError) as error:
            raise ValueError(f"{name}: {error}") from None
    kind = data.dtype.kind
    if kind in _NUMBER_KINDS:
        numbers_read = data
    elif kind in "UO":
        numbers_read = np.empty(data.shape, dtype=np.float64)
        unknown = np.zeros(data.shape, dtype=bool)
        for index, element in np.ndenumerate(data):
            number = _element_number(name, index, element, angle, unknown_allowed)
            if number is None:
                unknown[index] = True
            else:
                numbers_read[index] = number
        if unknown.any():
            numbers_read[unknown] = 0.0
            mask = unknown if mask is None else (mask | unknown)
    else:
        _refuse_dtype(name, data.dtype)
    numbers_read = np.asarray(numbers_read, dtype=np.float64)
    if mask is not None:
        return np.ma.masked_array(numbers_read, mask)
    return numbers_read


def classify(psi1: ArrayLike | str, psi2: ArrayLike | str, ratio: ArrayLike | str,
             tg_ratio: ArrayLike | str | None = None) -> dict[str, np.ndarray]:
    """Classify grasps: what squeezing does to each (slide, jam, break3, ...).

    psi1, psi2 -- the fingers' inward normal directions, radians (any real value), or text
        as the CLI takes it: "pi", "-pi/4", "7pi/6", "-45deg" (a str, or str elements).
    ratio -- the moment-arm ratio t2/t3.
    tg_ratio -- t_g/t3, strictly between -1 and 0; None (the default), a masked element or a
        None element means unknown for that grasp.

    Each a number, a numpy array of bool, integers or floats, or a list (or object array)
    of numbers and text; they broadcast together as numpy broadcasts. Returns a dict of
    numpy arrays of the broadcast shape (0-d for scalars), with the keys of
    CLASSIFY_FIELDS: psi1 reduced to [0, 2pi), psi2 to (-pi, pi], ratio, tg_ratio
    (float64, NaN where unknown), outcome (fixed-width str), outcome_code (int8, the index
    in OUTCOMES), and n21, n23, n24, c2_star, c1_star, margin_angle, margin_ratio (float64,
    NaN where unknown) -- the values the CLI prints.

    Raises ValueError, with the CLI's sentence and the element's index, for a value the
    model refuses (NaN, infinity, tg_ratio outside (-1, 0)), for text that is not a number,
    for values that are not real numbers (complex, dates, bytes; None or masked but in
    tg_ratio) and for shapes that do not broadcast. Ctrl-C (KeyboardInterrupt) stops it.
    """
    return _iglic._classify(*(_grasp_input(v, k) for k, v in
                              enumerate((psi1, psi2, ratio, tg_ratio))))


def _key_path(path, key):
    # A JSON path's next step, as the io layer writes it: `$.cg`, `$["a key"]`.
    if isinstance(key, str) and key.isidentifier():
        return f"{path}.{key}"
    return f"{path}[{json.dumps(key)}]"


def _plain_json(value, path):
    """value as json.dumps writes it (numpy arrays and scalars as the lists and numbers they
    hold), refusing NaN and infinity, which JSON cannot hold, by their JSON path."""
    if isinstance(value, Mapping):
        return {key: _plain_json(item, _key_path(path, key)) for key, item in value.items()}
    if isinstance(value, (str, bool, type(None))):
        return value
    if hasattr(value, "tolist") and not isinstance(value, (int, float)):
        value = value.tolist()  # numpy arrays and scalars
    if isinstance(value, (list, tuple)):
        return [_plain_json(item, f"{path}[{i}]") for i, item in enumerate(value)]
    if isinstance(value, float) and not math.isfinite(value):
        raise ValueError(f"{path}: {value!r} must be a finite number")
    if isinstance(value, (str, bool, int, float, type(None))):
        return value
    raise TypeError(f"{path}: {type(value).__name__} is not an object's JSON value")


def _object_text(description, path):
    return json.dumps(_plain_json(description, path), allow_nan=False)


def analyze(objects: Mapping | Sequence[Mapping] | str | bytes | os.PathLike, *,
            vertex_margin: float = NEAR_VERTEX_FRACTION, keep_going: bool = False,
            input_format: str | None = None) -> dict | list[dict]:
    """Rest each object on the support, find its grasp and answer, as `iglic analyze`.

    objects -- one object as a dict (docs/objects.md: "polygon", "fingers", optional
        "name", "cg", "rest_on_edge"; numpy arrays are fine as values), a list of them, a
        document {"objects": [...]} as json.load reads a file of several, or
        the path of a JSON or JSON Lines file of objects (str, bytes or os.PathLike), read
        as the CLI reads it (format from the extension, or input_format="json" or "jsonl").
    vertex_margin -- warn about a contact within this fraction of its edge's length from a
        vertex, in [0, 0.5) (the CLI's --vertex-margin).
    keep_going -- give a bad object a record with outcome "error" and its message under
        the key "error", which follows the ANALYSIS_FIELDS in that record only (as in the
        CLI's `--keep-going --format jsonl` records), instead of raising.

    Returns one record per object, a dict keyed by ANALYSIS_FIELDS in that order: the
    values of the CLI's JSON records (`analyze --format jsonl`) as json.loads reads them,
    None where unknown. A dict in gives one record; a list or a file, a list of records.

    Raises ValueError with the CLI's message for a bad object (named by its place in the
    JSON document made of the dicts, `objects:LINE:COLUMN: $.objects[i] (name): ...`, one
    object a line; or in the file) and for input that is not JSON; OSError for a file
    that cannot be read; ValueError naming the JSON path for NaN or infinity in the dicts
    (`$.objects[1].cg[0]: nan must be a finite number`), which JSON cannot hold, also with
    keep_going; TypeError for what is neither objects nor a path. Unknown keys are warned
    about (UserWarning), as the CLI warns.
    """
    if isinstance(objects, (str, bytes, os.PathLike)):
        records = _iglic._analyze_file(os.fsdecode(objects), input_format, float(vertex_margin),
                                       bool(keep_going))
        return json.loads(records)
    if not isinstance(objects, Mapping) and not isinstance(objects, (list, tuple)):
        try:
            objects = list(objects)
        except TypeError:
            raise TypeError(f"objects: {type(objects).__name__} is not an object (a dict), a "
                            f"sequence of them, or a file's path") from None
    if input_format is not None:
        raise ValueError("input_format applies to a file of objects, not to dicts")
    # A dict is one object, unless it is a whole document {"objects": [...]}, as
    # json.load gives a file of several: then, as the file would, it gives a list.
    document = isinstance(objects, Mapping) and "objects" in objects
    single = isinstance(objects, Mapping) and not document
    if single or document:
        text = _object_text(objects, "$")
    else:
        text = '{"objects": [' + ",\n".join(_object_text(o, f"$.objects[{i}]")
                                              for i, o in enumerate(objects)) + "]}"
    records = json.loads(_iglic._analyze_text(text, _OBJECTS_SOURCE, float(vertex_margin),
                                              bool(keep_going)))
    return records[0] if single and records else records


def _file_path(path):
    # A path as the native module takes it: the bytes the system's calls take, so that a
    # name os.listdir gives (surrogate-escaped where it is not UTF-8) is the same file.
    if not isinstance(path, (str, bytes, os.PathLike)):
        raise TypeError(f"path must be a str, bytes or os.PathLike, not {type(path).__name__}")
    return os.fsencode(path)


def _optional_text(name, value):
    if value is not None and not isinstance(value, str):
        raise TypeError(f"{name} must be a str or None, not {type(value).__name__}")
    return value


def _page_number(name, value, optional=False):
    if optional and value is None:
        return None
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        raise TypeError(f"{name} must be a number{' or None' if optional else ''}, not "
                        f"{type(value).__name__}")
    return float(value)


def _page(title, width, height, scale, format):
    return (_optional_text("title", title), _page_number("width", width),
            _page_number("height", height), _page_number("scale", scale, optional=True),
            _optional_text("format", format))


def chart(path: str | bytes | os.PathLike, ratios: ArrayLike | None = None, *,
          shade: bool = False, title: str | None = None, degrees: bool = False,
          width: float = 800, height: float = 600, scale: float | None = None,
          format: str | None = None) -> None:
    """Draw the chart's curves C to a file, as `iglic chart`.

    path -- the file (str, bytes or os.PathLike; a name os.listdir gives, also one that is
        not UTF-8, names that file); its extension (.png, .svg, .pdf) gives the format
        unless format="png", "svg" or "pdf" does (they must agree). It is replaced only once
        the chart is complete.
    ratios -- the curve family, moment-arm ratios t2/t3: None for DEFAULT_RATIOS, a number
        for one curve, a sequence (empty for none).
    shade -- with one ratio: shade region B4 below its curve (the paper's Fig. 3).
    title -- the title; None for the CLI's ("Initial Grasp Liftability Chart", with the
        shaded ratio), "" for none.
    degrees -- label the axes in degrees, not fractions of pi.
    width, height -- the page, pixels for PNG and points for SVG and PDF (300 to 10000 and
        200 to 10000); scale -- PNG device pixels per pixel (0.25 to 8).

    The same arguments give the CLI's bytes. Raises ValueError with the CLI's sentences
    for a page, format or ratio it refuses, TypeError for an argument of the wrong type
    (title and format str or None, width, height and scale numbers), OSError where the file
    cannot be written.
    """
    path = _file_path(path)
    title, width, height, scale, format = _page(title, width, height, scale, format)
    _iglic._chart(path, ratios, bool(shade), title, bool(degrees), width, height, scale, format)


def plot(path: str | bytes | os.PathLike, psi1: ArrayLike | str, psi2: ArrayLike | str,
         ratio: ArrayLike | str, tg_ratio: ArrayLike | str | None = None,
         names: Sequence[str | None] | None = None, *, ratios: ArrayLike | None = None,
         shade: bool = False, title: str | None = None, degrees: bool = False,
         width: float = 800, height: float = 600, scale: float | None = None,
         format: str | None = None) -> None:
    """Classify grasps and draw them on the chart, each with its curve C, as `iglic plot`.

    psi1, psi2, ratio, tg_ratio -- the grasps, as classify takes them (scalars or arrays
        that broadcast together; the grasps in C order).
    names -- one str per grasp (a sequence, not one str), or None; a name that is None or
        empty shows as "grasp N", N from 1.
    title -- None for "Initial Grasp Liftability Chart: N grasps", "" for none.
    shade -- when every grasp on the chart has the same ratio: shade region B4 below its
        curve.
    path, ratios, degrees, width, height, scale, format -- as for chart().

    The same grasps and arguments give the bytes of the CLI's plot of a file of those
    grasps with the same title. Raises ValueError as classify does for a refused grasp,
    and as chart does; TypeError as chart does, and for names that are one str or hold
    what is not a str or None.
    """
    path = _file_path(path)
    title, width, height, scale, format = _page(title, width, height, scale, format)
    if names is not None:
        if isinstance(names, (str, bytes)):
            raise TypeError("names must be a sequence of str (one per grasp) or None, not a "
                            f"single {type(names).__name__}")
        listed = []
        for i, name in enumerate(names):
            if name is not None and not isinstance(name, str):
                raise TypeError(f"names[{i}] must be a str or None, not {type(name).__name__}")
            listed.append("" if name is None else str(name))  # None: no name, "grasp N"
        names = listed
    grasps = [_grasp_input(v, k) for k, v in enumerate((psi1, psi2, ratio, tg_ratio))]
    _iglic._plot(path, *grasps, names, ratios, bool(shade), title, bool(degrees), width, height,
                 scale, format)
