"""Type stubs of the compiled module (see the docstrings at run time for the paper equations)."""

from os import PathLike
from typing import Any, Dict, List, Literal, Mapping, Optional, Sequence, Tuple, Union

from ._table import Result, Table

Numbers = Union[float, Sequence[float], Any]  # a number, a sequence or a numpy array
Ints = Union[int, Sequence[int], range, Any]
Path = Union[str, "PathLike[str]"]
Component = Literal["axial", "circumferential", "radial"]

class NumericalError(RuntimeError): ...

def presets() -> List[str]: ...
def preset_toml(name: str) -> str: ...
def version() -> str: ...
def report(tyres: Optional[Sequence[Union["Tyre", str]]] = None, out: Path = "report") -> Dict[str, Any]: ...

class Tyre:
    @classmethod
    def preset(cls, name: str) -> "Tyre": ...
    @classmethod
    def from_toml(cls, path: Path) -> "Tyre": ...
    @classmethod
    def from_toml_text(cls, text: str, source: str = "<text>") -> "Tyre": ...
    @classmethod
    def from_dict(cls, d: Mapping[str, Any], source: str = "<dict>") -> "Tyre": ...
    def with_values(self, values: Mapping[str, Any]) -> "Tyre": ...
    def get(self, key: str) -> Any: ...
    @property
    def name(self) -> str: ...
    @property
    def description(self) -> Optional[str]: ...
    @property
    def origin(self) -> str: ...
    @property
    def sections(self) -> List[str]: ...
    def to_dict(self) -> Dict[str, Any]: ...
    def to_toml(self) -> str: ...
    @property
    def ring(self) -> "Ring": ...
    @property
    def shell(self) -> "Shell": ...
    @property
    def belt(self) -> "Belt": ...
    @property
    def rolling(self) -> "Rolling": ...

class Ring:
    def modes(
        self,
        speeds_rad_s: Optional[Numbers] = None,
        n: Optional[Ints] = None,
        model: Literal["inextensible", "extensible", "both"] = "both",
        spin_tension: bool = False,
    ) -> Table: ...
    def critical_speeds(self, n: Optional[Ints] = None, spin_tension: bool = False) -> Table: ...
    def shape(
        self, n: int = 2, speed_rad_s: float = 0.0, time_s: float = 0.0, points: int = 361, spin_tension: bool = False
    ) -> Table: ...

class Shell:
    def modes(
        self,
        speed_rad_s: Optional[Numbers] = None,
        n: Optional[Ints] = None,
        fmax_hz: float = 1500.0,
        edge_conditions: Optional[Literal["paper", "natural"]] = None,
        verify: bool = False,
        speeds_rad_s: Optional[Numbers] = None,
        theory: Optional[Literal["paper", "sanders"]] = None,
    ) -> Table: ...
    def shape(
        self,
        n: int = 9,
        m: int = 0,
        speed_rad_s: float = 0.0,
        direction: Optional[Literal["forward", "backward", "standing"]] = None,
        in_plane: bool = False,
        fmax_hz: float = 3000.0,
        points: int = 101,
        field: bool = False,
        phi_points: int = 73,
        time_s: float = 0.0,
        edge_conditions: Optional[Literal["paper", "natural"]] = None,
        theory: Optional[Literal["paper", "sanders"]] = None,
    ) -> Table: ...
    def campbell(
        self,
        speeds_rad_s: Optional[Numbers] = None,
        n: Optional[Ints] = None,
        fmax_hz: float = 1500.0,
        speed_range: Optional[Tuple[float, float, int]] = None,
        edge_conditions: Optional[Literal["paper", "natural"]] = None,
        theory: Optional[Literal["paper", "sanders"]] = None,
    ) -> Table: ...

class Belt:
    def map(
        self,
        nmax: int = 36,
        fmax_hz: float = 1000.0,
        df_hz: float = 1.0,
        speed_rad_s: float = 0.0,
        force: Component = "radial",
        response: Optional[Component] = None,
        force_at_m: float = 0.0,
        response_at_m: float = 0.0,
    ) -> Result: ...
    def mobility(
        self,
        theta_deg: Optional[Numbers] = None,
        nmax: Optional[int] = None,
        fmax_hz: float = 1000.0,
        df_hz: float = 1.0,
        speed_rad_s: float = 0.0,
        force: Component = "radial",
        response: Optional[Component] = None,
        force_at_m: float = 0.0,
        response_at_m: float = 0.0,
        nmax_tolerance: Optional[float] = None,
        nmax_cap: Optional[int] = None,
    ) -> Result: ...
    def mobility_uff58(
        self,
        path: Path,
        theta_deg: Optional[Numbers] = None,
        nmax: Optional[int] = None,
        fmax_hz: float = 1000.0,
        df_hz: float = 1.0,
        speed_rad_s: float = 0.0,
        force: Component = "radial",
        response: Optional[Component] = None,
        force_at_m: float = 0.0,
        response_at_m: float = 0.0,
        nmax_tolerance: Optional[float] = None,
        nmax_cap: Optional[int] = None,
    ) -> None: ...
    def peaks(
        self,
        n: Optional[Ints] = None,
        nmax: int = 36,
        fmax_hz: float = 1000.0,
        df_hz: float = 1.0,
        speed_rad_s: float = 0.0,
        force: Component = "radial",
        response: Optional[Component] = None,
        force_at_m: float = 0.0,
        response_at_m: float = 0.0,
    ) -> Table: ...
    def impulse(
        self,
        theta_deg: Optional[Numbers] = None,
        nmax: int = 36,
        fmax_hz: float = 1000.0,
        df_hz: float = 1.0,
        speed_rad_s: float = 0.0,
        force: Component = "radial",
        response: Optional[Component] = None,
        force_at_m: float = 0.0,
        response_at_m: float = 0.0,
    ) -> Result: ...
    def closed_form(
        self,
        phi_s_deg: Optional[float] = None,
        rotation_frequency_hz: Optional[float] = None,
        arc_length_m: Optional[float] = None,
        bandwidth_hz: Optional[Tuple[float, float]] = None,
        breathing_frequency_hz: Optional[float] = None,
        bending_n: Optional[Ints] = None,
        thickness_csv: Optional[Path] = None,
    ) -> Table: ...
    def params(self) -> Tuple[Dict[str, Any], Dict[str, Any]]: ...

class Rolling:
    def modes(
        self,
        speeds_rad_s: Optional[Numbers] = None,
        fmax_hz: float = 200.0,
        which: Literal["loaded", "unloaded", "both"] = "both",
        speeds_kmh: Optional[Numbers] = None,
    ) -> Table: ...
    def special_point(self) -> Dict[str, Any]: ...
    def discriminant(self, speed_rad_s: float = 152.55, fmax_hz: float = 200.0) -> Dict[str, Any]: ...
    def campbell(
        self,
        speeds_rad_s: Optional[Numbers] = None,
        fmax_hz: float = 200.0,
        speed_range: Optional[Tuple[float, float, int]] = None,
    ) -> Table: ...
    def shape(self, speed_rad_s: float, f_hz: float, points: int = 361) -> Table: ...
    def identify(self, frequencies: Union[Path, Mapping[str, Any], Table], rho_r3: Optional[float] = None) -> Dict[str, Any]: ...
