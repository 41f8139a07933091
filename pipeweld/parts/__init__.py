"""Catalogues of real parts: motors, gearboxes, actuators and link profiles.

A base layer, beside :mod:`pipeweld.parts.materials`: each module reads one packaged
catalogue (``pipeweld/data/*.yaml``), every entry naming its datasheet and marking
its estimates. It imports only the base layers below it (outputs, exceptions).
"""

__all__ = [
    "actuators",
    "gearboxes",
    "materials",
    "motors",
    "profiles",
]
