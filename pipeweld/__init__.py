"""pipeweld: design, analyse and simulate a pipe-welding robot with a fixed plinth."""

from pipeweld.config import Config, load_config
from pipeweld.exceptions import (
    ConfigError,
    InfeasiblePath,
    ModelError,
    OutputPathError,
    PipeweldError,
)

__version__ = "0.1.0"

__all__ = [
    "Config",
    "ConfigError",
    "InfeasiblePath",
    "ModelError",
    "OutputPathError",
    "PipeweldError",
    "__version__",
    "load_config",
]
