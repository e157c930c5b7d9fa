# Type stubs of the package iglic (docs/python.md).
import os
from collections.abc import Mapping, Sequence
from typing import Any, Literal, Optional, TypedDict, Union, overload

import numpy as np
import numpy.typing as npt

__version__: str

#: The outcomes in the order of classify's outcome_code: slide, jam, break3, break4,
#: break34, break3or4.
OUTCOMES: tuple[str, ...]
#: classify's keys, in order: psi1, psi2, ratio, tg_ratio, outcome, outcome_code, n21, n23,
#: n24, c2_star, c1_star, margin_angle, margin_ratio.
CLASSIFY_FIELDS: tuple[str, ...]
#: analyze's record keys, in order (docs/objects.md lists each).
ANALYSIS_FIELDS: tuple[str, ...]
#: The chart's default curve family, moment-arm ratios t2/t3.
DEFAULT_RATIOS: tuple[float, ...]
#: analyze's default vertex_margin.
NEAR_VERTEX_FRACTION: float

#: An angle in radians, or as the CLI writes one ("pi", "-pi/4", "7pi/6", "-45deg").
_Angles = Union[npt.ArrayLike, str]
_Numbers = Union[npt.ArrayLike, str]
_Path = Union[str, bytes, os.PathLike[str], os.PathLike[bytes]]
_ImageFormat = Literal["png", "svg", "pdf"]

def classify(
    psi1: _Angles,
    psi2: _Angles,
    ratio: _Numbers,
    tg_ratio: Optional[Union[_Numbers, np.ma.MaskedArray[Any, Any]]] = None,
) -> dict[str, npt.NDArray[Any]]: ...

#: A document as json.load reads a file of several objects: analyze gives a list.
class _Document(TypedDict):
    objects: Sequence[Mapping[str, Any]]

@overload
def analyze(
    objects: _Document,
    *,
    vertex_margin: float = ...,
    keep_going: bool = ...,
    input_format: None = ...,
) -> list[dict[str, Any]]: ...
#: One object's dict gives one record; a Mapping that is a document {"objects": [...]}
#: (which no type tells from an object's) a list of them.
@overload
def analyze(
    objects: Mapping[str, Any],
    *,
    vertex_margin: float = ...,
    keep_going: bool = ...,
    input_format: None = ...,
) -> Union[dict[str, Any], list[dict[str, Any]]]: ...
@overload
def analyze(
    objects: Union[Sequence[Mapping[str, Any]], _Path],
    *,
    vertex_margin: float = ...,
    keep_going: bool = ...,
    input_format: Optional[Literal["json", "jsonl"]] = ...,
) -> list[dict[str, Any]]: ...

def chart(
    path: _Path,
    ratios: Optional[npt.ArrayLike] = None,
    *,
    shade: bool = False,
    title: Optional[str] = None,
    degrees: bool = False,
    width: float = 800,
    height: float = 600,
    scale: Optional[float] = None,
    format: Optional[_ImageFormat] = None,
) -> None: ...

def plot(
    path: _Path,
    psi1: _Angles,
    psi2: _Angles,
    ratio: _Numbers,
    tg_ratio: Optional[Union[_Numbers, np.ma.MaskedArray[Any, Any]]] = None,
    names: Optional[Sequence[Optional[str]]] = None,
    *,
    ratios: Optional[npt.ArrayLike] = None,
    shade: bool = False,
    title: Optional[str] = None,
    degrees: bool = False,
    width: float = 800,
    height: float = 600,
    scale: Optional[float] = None,
    format: Optional[_ImageFormat] = None,
) -> None: ...
