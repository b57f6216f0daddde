"""Type stubs of zmpkit's compiled extension (python/src/*.cpp)."""

import os
from typing import Any, Callable, Literal, Optional, Sequence, Union

import numpy as np
import numpy.typing as npt

_Path = Union[str, os.PathLike[str]]
_Float = npt.NDArray[np.float64]

class ZmpkitError(Exception):
    """An input zmpkit cannot read or analyse; ``diagnostics`` holds every Diagnostic reported."""
    diagnostics: list[Diagnostic]

class ZmpkitWarning(UserWarning):
    """A warning zmpkit reported about an input (``path:line:column: warning: message``)."""

class Diagnostic:
    """One problem or remark about an input: where (0 when not known) and what."""
    @property
    def severity(self) -> str:
        """One of "note", "warning", "error"."""
    @property
    def path(self) -> str: ...
    @property
    def line(self) -> int: ...
    @property
    def column(self) -> int: ...
    @property
    def channel(self) -> str: ...
    @property
    def message(self) -> str: ...

class Model:
    """A robot model: links with masses and inertias, joints, force sensors and soles (SI units)."""
    @property
    def name(self) -> str: ...
    @property
    def source_path(self) -> str: ...
    @property
    def total_mass(self) -> float:
        """[kg]"""
    @property
    def nq(self) -> int:
        """The number of joint coordinates: len(q)."""
    @property
    def floating_base(self) -> bool: ...
    @property
    def joint_names(self) -> list[str]:
        """Joint names in q order."""
    @property
    def joints(self) -> list[dict[str, Any]]:
        """name, type, child_link, parent_link, q_index (None for fixed/free), axis, X_PJ (4x4), lower, upper, velocity_limit, effort_limit."""
    @property
    def links(self) -> list[dict[str, Any]]:
        """name, parent, mass [kg], p_LLcom (3,) [m], I_Lcom_L (3, 3) [kg m^2]; parents first."""
    @property
    def sensors(self) -> list[dict[str, Any]]:
        """name, type, link, X_LS (4x4), side, wrench_sign."""
    @property
    def soles(self) -> list[dict[str, Any]]:
        """name, link, X_LF (4x4), polygon_F (k, 2) [m], origin, side."""
    def com(self, q: Optional[Sequence[float]] = None, base_pose: Optional[npt.ArrayLike] = None) -> _Float:
        """The whole-body CoM in world (3,) [m] at q (None: zeros) and base pose X_WB (4x4; None: the model's)."""
    def link_poses(self, q: Optional[Sequence[float]] = None,
                   base_pose: Optional[npt.ArrayLike] = None) -> dict[str, _Float]:
        """Every link frame in world, X_WL, as link name -> 4x4 matrix (copies)."""

def load_model(path: _Path, *, sole_files: Sequence[_Path] = ..., foot_links: Sequence[str] = ...) -> Model:
    """Loads a robot model (VRML97, URDF, MJCF, SDF, Choreonoid .body, RBDL Lua). Raises ZmpkitError."""

class Channel:
    """One channel of a trial on its time base, in SI units."""
    @property
    def role(self) -> str: ...
    @property
    def qualifier(self) -> str: ...
    @property
    def frame(self) -> str: ...
    @property
    def source(self) -> str: ...
    @property
    def components(self) -> list[str]: ...
    @property
    def units(self) -> list[str]: ...
    @property
    def values(self) -> _Float:
        """(n, components), NaN where masked: a read-only view (no copy)."""
    @property
    def valid(self) -> npt.NDArray[np.bool_]:
        """(n, components) validity mask (a copy)."""

class Trial:
    """An imported trial: time base, channels, model, settings and the import report."""
    @property
    def name(self) -> str: ...
    @property
    def path(self) -> str: ...
    @property
    def t(self) -> _Float:
        """(n,) time [s], a read-only view."""
    def __len__(self) -> int: ...
    @property
    def channels(self) -> dict[str, Channel]:
        """By key: the role, and ":qualifier" when it has one ("foot_force:lfsensor")."""
    @property
    def model(self) -> Optional[Model]: ...
    @property
    def settings(self) -> dict[str, Any]: ...
    @property
    def report(self) -> dict[str, Any]:
        """zmpkit info --json's document: what the import read, dropped, masked and resampled per file, the time
        base, the channels, the joints and what the trial resolved; "text" is zmpkit info's report text."""
    @property
    def diagnostics(self) -> list[Diagnostic]: ...

def import_trial(path: _Path, format: Optional[str] = None, model: Union[None, _Path, Model] = None, *,
                 missing_joints: str = "error", resample_hz: Optional[float] = None,
                 time_jitter_tolerance_s: Optional[float] = None) -> Trial:
    """Imports a trial (a folder with trial.yaml, a manifest, a log file or base name). Raises ZmpkitError."""

class Analysis:
    """The analysis of one trial; series are read-only views of its buffers that keep it alive."""
    @property
    def trial_name(self) -> str: ...
    @property
    def dt(self) -> float: ...
    def __len__(self) -> int: ...
    @property
    def t(self) -> _Float: ...
    @property
    def series(self) -> dict[str, npt.NDArray[Any]]:
        """series.csv's series by name: (n, 2) ZMPs/CoPs, (n, 3) com/com_acc, (n,) fz:/margin:, (n,) bool contact:."""
    @property
    def series_names(self) -> list[str]: ...
    @property
    def phase(self) -> list[str]: ...
    @property
    def metrics(self) -> dict[str, Any]:
        """metrics.json as a dict."""
    @property
    def settings(self) -> dict[str, Any]: ...
    @property
    def comparisons(self) -> list[dict[str, Any]]: ...
    @property
    def checks(self) -> list[dict[str, Any]]: ...
    @property
    def counts(self) -> dict[str, Any]: ...
    @property
    def events(self) -> list[dict[str, Any]]: ...
    @property
    def phases(self) -> list[dict[str, Any]]: ...
    @property
    def contacts(self) -> list[dict[str, Any]]: ...
    @property
    def flags(self) -> list[dict[str, Any]]: ...
    @property
    def steps(self) -> list[dict[str, Any]]: ...
    @property
    def diagnostics(self) -> list[Diagnostic]: ...
    def write(self, out: _Path) -> None:
        """Writes series.csv, events.csv, intervals.csv, sweep.csv and metrics.json into the folder out."""

def analyze(trial: Trial, *, lowpass_hz: Union[float, Literal["auto"], None] = None, lowpass_order: Optional[int] = None,
            no_lowpass: bool = False, base_lowpass_hz: Union[float, Literal["auto"], None] = None,
            no_base_lowpass: bool = False,
            sg_window: Optional[float] = None, sg_order: Optional[int] = None, no_savitzky_golay: bool = False,
            wrench_lowpass_hz: Optional[float] = None, contact_on: Optional[float] = None,
            contact_off: Optional[float] = None, min_contact: Optional[float] = None,
            min_gap: Optional[float] = None, max_zmp_speed: Optional[float] = None,
            outside_sole: Optional[float] = None, h_ref: Optional[float] = None, plane_z: Optional[float] = None,
            no_mass_compensation: bool = False, sweep: Optional[Sequence[float]] = None,
            max_lag: Optional[float] = None, max_logged_link_rms: Optional[float] = None,
            dcm_height: Optional[float] = None, xcom_length: Optional[float] = None,
            derivatives: Optional[Literal["auto", "logged", "differentiate"]] = None) -> Analysis:
    """Analyses a trial (zmpkit analyze); each keyword is the CLI option of that name, None its default.
    Raises ValueError for a refused setting, ZmpkitError for a trial that cannot be analysed."""

class Figure:
    """One figure of the set, as data; drawn by the library's renderer on demand."""
    @property
    def name(self) -> str:
        """The file stem: "fig3_reference_zmp", ..."""
    @property
    def csv(self) -> str:
        """The numbers behind it, as the CSV zmpkit figures writes."""
    def png(self, dpi: float = 100.0) -> bytes:
        """The figure as PNG bytes."""
    def svg(self) -> bytes:
        """The figure as SVG bytes."""
    def pdf(self) -> bytes:
        """The figure as PDF bytes."""
    def save(self, path: _Path, dpi: float = 300.0) -> None:
        """Draws it to path, the format by its extension (.png, .pdf, .svg)."""
    def _repr_png_(self) -> bytes: ...

def figures(analysis: Analysis, out: Optional[_Path] = None, *, formats: Sequence[str] = ("png", "pdf", "svg"),
            dpi: float = 300.0, column: str = "single",
            window: Optional[tuple[float, float]] = None, fig1: bool = True, fig1_time: Optional[float] = None,
            fig1_camera: str = "three-quarter") -> dict[str, Figure]:
    """The figure set by name, as zmpkit figures makes it: Fig.1 (fig1_robot_model, the robot in 3-D at fig1_time,
    None: the first valid sample; fig1_camera: front, side, three-quarter or top; fig1=False leaves it out) and the
    2-D figures; with out, also written there as the CLI writes it."""

def report(trials: Sequence[_Path] = (), out: _Path = "report", *, batch: Optional[_Path] = None,
           jobs: Optional[int] = None, force: bool = False,
           progress: Optional[Callable[[dict[str, Any]], None]] = None) -> dict[str, Any]:
    """A batch report (zmpkit report) of the trials or a batch file into out; progress is called per trial."""
