"""Type stub of the sculptkit module (app/python): Sculpt Transfer, Bandage and Relax for Python.

Positions are float64 numpy arrays of shape (n, 3), weights float64 arrays of shape (n,).
Bad input raises sculptkit.Error with the one-line message of sculptkit-cli.
"""
from typing import Dict, List, Optional, Sequence, Tuple, Union, overload

import numpy as np
import numpy.typing as npt

Positions = npt.NDArray[np.float64]  # (n, 3)
Weights = npt.NDArray[np.float64]  # (n,)
Indices = Union[Sequence[int], npt.NDArray[np.integer]]

class Error(Exception):
    """A failure about one input or output: "<where>: <problem>"."""

class Topology:
    """Polygon connectivity shared by every shape of a character (faces keep their order)."""
    def __init__(self, faces: Sequence[Indices], num_vertices: Optional[int] = None) -> None: ...
    @staticmethod
    def from_csr(face_start: Indices, face_vertices: Indices,
                 num_vertices: Optional[int] = None) -> Topology: ...
    @property
    def num_vertices(self) -> int: ...
    @property
    def num_faces(self) -> int: ...
    @property
    def num_components(self) -> int: ...
    @property
    def faces(self) -> List[List[int]]: ...
    @property
    def face_start(self) -> npt.NDArray[np.int32]: ...
    @property
    def face_vertices(self) -> npt.NDArray[np.int32]: ...
    def same_connectivity(self, other: Topology) -> bool: ...

def check_same_connectivity(source: Topology, target: Topology, source_name: str = "source",
                            target_name: str = "target") -> None: ...
def quad_sphere(n: int, radius: float = 1.0) -> Tuple[Topology, Positions]: ...

class Document:
    """One character: rest mesh and ordered, named sculpts (full positions)."""
    @property
    def path(self) -> str: ...
    @property
    def format(self) -> str: ...
    @property
    def num_vertices(self) -> int: ...
    @property
    def topology(self) -> Topology: ...
    @property
    def faces(self) -> List[List[int]]: ...
    rest: Positions
    sculpts: Dict[str, Positions]
    @property
    def sculpt_names(self) -> List[str]: ...
    @property
    def warnings(self) -> List[str]: ...
    def sculpt(self, name: str) -> Positions: ...
    def set_sculpt(self, name: str, positions: Positions) -> None: ...
    def remove_sculpt(self, name: str) -> None: ...
    def save(self, path: str, normal_deltas: bool = False, sparse: bool = False) -> list[str]: ...
    @property
    def animations(self) -> Dict[str, Tuple[float, float]]: ...
    def posed(self, pose: str = "bind", weights: Dict[str, float] = {}) -> Positions: ...
    def add_corrective(self, name: str, pose: str, fixed_posed: Positions, static_tolerance: float = 0.0,
                       weights: Dict[str, float] = {}) -> Dict[str, float]: ...

def load(path: str) -> Document: ...

class TransferTarget:
    """Sculpt Transfer onto one target: factored once, then any number of sculpts."""
    def __init__(self, topology: Topology, target_rest: Positions, name: str = "target") -> None: ...
    @overload
    def transfer(self, source_rest: Positions, sculpts: Dict[str, Positions], method: str = "pixar",
                 mask: Optional[Weights] = None, hold_static_vertices: bool = True,
                 static_tolerance: float = 1e-9, threads: int = 0) -> Dict[str, Positions]: ...
    @overload
    def transfer(self, source_rest: Positions, sculpts: Sequence[Positions], method: str = "pixar",
                 mask: Optional[Weights] = None, hold_static_vertices: bool = True,
                 static_tolerance: float = 1e-9, threads: int = 0) -> List[Positions]: ...
    @property
    def degenerate_target_faces(self) -> int: ...
    @property
    def degenerate_source_faces(self) -> int: ...

class BandageStats:
    @property
    def update(self) -> str: ...  # 'none' | 'solve_only' | 'update' | 'refactor'
    free_vertices: int
    added: int
    removed: int
    volume_change: float
    volume_steps: int
    region_vertices: int
    factor_entries: int
    factor_ms: float
    solve_ms: float
    total_ms: float
    message: str

class Bandage:
    """Bandage: smooth fill of a selected region; keeps its factor between solves."""
    def __init__(self, topology: Topology, rest: Positions, power: int = 2,
                 laplacian: str = "polygon", keep_volume: bool = False) -> None: ...
    def solve(self, shape: Positions, weights: Weights) -> Positions: ...
    keep_volume: bool
    @property
    def power(self) -> int: ...
    @property
    def laplacian(self) -> str: ...
    @property
    def last_stats(self) -> BandageStats: ...

class RelaxStats:
    moving_vertices: int
    pinned_border_vertices: int
    rotation_steps: int
    factorizations: int

class Relax:
    """Rest-aware Relax inside a selection."""
    def __init__(self, topology: Topology, rest: Positions) -> None: ...
    def relax(self, shape: Positions, weights: Weights, iterations: int = 20, step: float = 0.5,
              alpha: float = 1.0, volume: float = 0.0, pin_border: bool = True,
              solver: str = "explicit", implicit_steps: int = 2, rotation_interval: int = 4,
              threads: int = 0) -> Positions: ...
    @property
    def last_stats(self) -> RelaxStats: ...
