"""Reading the ParaView snapshots a run writes (docs/run-output.md: VTK XML PolyData, ASCII)."""
import xml.etree.ElementTree as ET

import numpy as np


def piece(path):
    """The snapshot's one Piece element."""
    return ET.parse(path).getroot().find("PolyData/Piece")


def array(parent, name, components=1):
    """The values of the DataArray called `name` under `parent`, one row per tuple."""
    for a in parent.iter("DataArray"):
        if a.get("Name") == name:
            v = np.array(a.text.split(), float)
            return v.reshape(-1, components) if components > 1 else v
    raise SystemExit(f"{parent.tag}: no DataArray {name!r} in the snapshot")


def points(p):
    """The piece's points (m), one row each."""
    return np.array(p.find("Points/DataArray").text.split(), float).reshape(-1, 3)
