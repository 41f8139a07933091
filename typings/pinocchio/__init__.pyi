# Minimal type stubs for the part of Pinocchio (PyPI `pin` 4.1) that pipeweld uses.
#
# `pin` ships a compiled Boost.Python module without type information (no py.typed,
# no .pyi). With `ignore_missing_imports` every `pin.Model` annotation would silently
# be `Any`; these stubs let mypy check the attributes pipeweld reads (e.g. `model.nv`
# on a RobotModel is an error). Only what pipeweld calls is declared; extend as needed.
# Read by mypy through `mypy_path = "typings"` in pyproject.toml; never shipped.
# Read-only at run time = @property here. Check against the installed pin with
#   MYPYPATH=typings python -m mypy.stubtest pinocchio --ignore-missing-stub
# (only "metaclass differs" remains: Boost.Python classes).

from collections.abc import Sequence
from typing import Any, overload

import numpy as np
from numpy.typing import ArrayLike, NDArray

_Array = NDArray[np.float64]

class SE3:
    rotation: _Array
    translation: _Array
    @property
    def homogeneous(self) -> _Array: ...
    def inverse(self) -> SE3: ...
    def __mul__(self, other: SE3) -> SE3: ...

class Motion:
    linear: _Array
    angular: _Array
    vector: _Array
    def __init__(self, linear: ArrayLike, angular: ArrayLike) -> None: ...

class Force:
    linear: _Array
    angular: _Array
    vector: _Array

class Inertia:
    mass: float
    lever: _Array
    inertia: _Array

class JointModel:
    @property
    def idx_q(self) -> int: ...
    @property
    def idx_v(self) -> int: ...
    def shortname(self) -> str: ...
    def extract(self) -> Any: ...  # the concrete joint model (e.g. .axis of a *Unaligned joint)

class Frame:
    name: str
    parentJoint: int
    placement: SE3

class Data:
    f: Sequence[Force]
    oMi: Sequence[SE3]
    oMf: Sequence[SE3]

class Model:
    @property
    def nq(self) -> int: ...
    @property
    def nv(self) -> int: ...
    @property
    def njoints(self) -> int: ...
    @property
    def names(self) -> Sequence[str]: ...
    @property
    def inertias(self) -> Sequence[Inertia]: ...
    @property
    def joints(self) -> Sequence[JointModel]: ...
    jointPlacements: Sequence[SE3]
    @property
    def parents(self) -> Sequence[int]: ...
    frames: Sequence[Frame]
    @property
    def idx_vs(self) -> Sequence[int]: ...
    armature: _Array
    gravity: Motion
    @overload
    def __init__(self) -> None: ...
    @overload
    def __init__(self, other: Model) -> None: ...
    def createData(self) -> Data: ...
    def getFrameId(self, name: str) -> int: ...
    def getJointId(self, name: str) -> int: ...
    def existJointName(self, name: str) -> bool: ...
    def existFrame(self, name: str) -> bool: ...

class GeometryObject:
    name: str
    parentJoint: int
    parentFrame: int
    placement: SE3
    geometry: Any  # an hpp-fcl shape (Box, Sphere, ...): its attributes depend on the shape
    meshColor: _Array

class CollisionPair:
    first: int
    second: int
    def __init__(self, first: int, second: int) -> None: ...

class GeometryModel:
    @property
    def ngeoms(self) -> int: ...
    @property
    def geometryObjects(self) -> Sequence[GeometryObject]: ...
    @property
    def collisionPairs(self) -> Sequence[CollisionPair]: ...
    def addCollisionPair(self, pair: CollisionPair) -> None: ...

class GeometryData:
    oMg: Sequence[SE3]
    @property
    def distanceRequests(self) -> Sequence[Any]: ...  # coal.DistanceRequest
    @property
    def distanceResults(self) -> Sequence[Any]: ...  # coal.DistanceResult
    def __init__(self, geometry_model: GeometryModel) -> None: ...

class GeometryType:
    VISUAL: GeometryType
    COLLISION: GeometryType

def buildModelFromXML(xml: str) -> Model: ...
def buildModelFromUrdf(filename: str) -> Model: ...
def buildGeomFromUrdfString(
    model: Model, xml: str, geometry_type: GeometryType
) -> GeometryModel: ...
def computeDistance(
    geometry_model: GeometryModel, geometry_data: GeometryData, pair_index: int
) -> Any: ...  # coal.DistanceResult
def computeDistances(geometry_model: GeometryModel, geometry_data: GeometryData) -> int: ...
def neutral(model: Model) -> _Array: ...
def forwardKinematics(
    model: Model, data: Data, q: ArrayLike, v: ArrayLike = ..., a: ArrayLike = ...
) -> None: ...
def updateFramePlacements(model: Model, data: Data) -> None: ...
def updateGeometryPlacements(
    model: Model, data: Data, geometry_model: GeometryModel, geometry_data: GeometryData
) -> None: ...
def rnea(model: Model, data: Data, q: ArrayLike, v: ArrayLike, a: ArrayLike) -> _Array: ...
def aba(model: Model, data: Data, q: ArrayLike, v: ArrayLike, tau: ArrayLike) -> _Array: ...
def crba(model: Model, data: Data, q: ArrayLike) -> _Array: ...
def computeGeneralizedGravity(model: Model, data: Data, q: ArrayLike) -> _Array: ...
def nonLinearEffects(model: Model, data: Data, q: ArrayLike, v: ArrayLike) -> _Array: ...
def computeKineticEnergy(model: Model, data: Data, q: ArrayLike, v: ArrayLike) -> float: ...
def computePotentialEnergy(model: Model, data: Data, q: ArrayLike) -> float: ...
