"""JSON documents: deterministic text (keys in insertion order, 2-space indent); numpy values
as Python, NaN and infinities as null. The same text for ``--json`` and for result files."""

from __future__ import annotations

import json
import math
import sys
from typing import Any


def json_safe(obj: Any) -> Any:
    """Make an object JSON-safe: numpy scalars/arrays to Python, NaN/inf to None."""
    np = sys.modules.get("numpy")  # a numpy value exists only once numpy is loaded
    if isinstance(obj, dict):
        return {str(k): json_safe(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [json_safe(v) for v in obj]
    if np is not None:
        if isinstance(obj, np.ndarray):
            return [json_safe(v) for v in obj.tolist()]
        if isinstance(obj, np.generic):
            obj = obj.item()
    if isinstance(obj, float) and not math.isfinite(obj):
        return None
    return obj


def dumps_json(obj: Any) -> str:
    """Deterministic JSON text (keys kept in insertion order, 2-space indent)."""
    return json.dumps(json_safe(obj), indent=2, allow_nan=False)
