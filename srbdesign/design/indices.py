"""The paper's comparison indices, in percent."""

from __future__ import annotations


def R_a(A_ari: float, A_irm: float) -> float | None:
    """Eq (23): ``R_a = (A_ARI / A_IRM - 1) x 100 %`` (None when the IRM peak is zero)."""
    return (A_ari / A_irm - 1.0) * 100.0 if A_irm > 0 else None


def R_d(D_ari: float, D_irm: float) -> float | None:
    """Eq (24): ``R_d = (1 - D_ARI / D_IRM) x 100 %`` (None when the IRM bearing never moved)."""
    return (1.0 - D_ari / D_irm) * 100.0 if D_irm > 0 else None


def Err_a(A_irm: float, A_srb: float) -> float | None:
    """Eq (17): ``Err_a = (A_IRM-SRB / A_SRB - 1) x 100 %`` (None when the SRB peak is zero)."""
    return (A_irm / A_srb - 1.0) * 100.0 if A_srb > 0 else None


def Err_d(D_irm: float, D_srb: float) -> float | None:
    """Eq (18): ``Err_d = (D_IRM-SRB / D_SRB - 1) x 100 %`` (None when the SRB never moved)."""
    return (D_irm / D_srb - 1.0) * 100.0 if D_srb > 0 else None


def mean_max_min(values) -> dict:
    """``{"mean": ..., "max": ..., "min": ...}`` of the values that are not None (all None when
    none are)."""
    vals = [v for v in values if v is not None]
    if not vals:
        return {"mean": None, "max": None, "min": None}
    return {"mean": sum(vals) / len(vals), "max": max(vals), "min": min(vals)}


def mean_max(values) -> dict:
    """``{"mean": ..., "max": ...}`` of the values that are not None (None, None when none are)."""
    st = mean_max_min(values)
    return {"mean": st["mean"], "max": st["max"]}
