#!/usr/bin/python3
"""The accuracy sweep's trend check on synthetic tables (tests/workflow/check_accuracy.py): it
must catch a deviation that shrinks by more than the chaos floor, pass one that shrinks within
it, take the floor as the range over the base and every floor run, and refuse a table that lacks
a floor run; the dashpot-share check must leave out a time_scale point with no complete cycle
(E_d not finite), compare the points on either side, and refuse fewer than two. Runs without the workflow (plain rows, as csv.DictReader gives them)."""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import check_accuracy as ca  # noqa: E402

ACC = {"floor_perturbations": [1e-3, 2e-3, 3e-3],
       "knobs": {"time_scale": [300, 1000, 3000], "safety": [0.1, 0.4], "particles": [600, 300],
                 "fluid": ["grid5x10", "lumped"], "coupling": [1, 10]}}
# The base's outputs; floor runs scatter E_d by up to +-0.5 (range 1.0 = 0.1 % of 1000).
BASE = {"E_d": 1000.0, "lambda_d": 0.1, "peak_du": 500.0, "bonds_broken": 0.0}
FLOOR_E_D = [1000.5, 999.5, 1000.2]


def row(knob, value, **out):
    return {"knob": knob, "value": str(value), **{k: str(v) for k, v in dict(BASE, **out).items()}}


def table(time_scale_e_d):
    """Rows with E_d along time_scale as given (the accurate end first); every other output and
    knob exactly the base, so only E_d along time_scale has steps to check."""
    rows = [row("base", "")] + [row("floor", p, E_d=e) for p, e in
                                zip(ACC["floor_perturbations"], FLOOR_E_D)]
    for k, values in ACC["knobs"].items():
        for i, v in enumerate(values):
            rows.append(row(k, v, E_d=time_scale_e_d[i]) if k == "time_scale" else row(k, v))
    by_knob_top = {}
    for r in rows:
        by_knob_top.setdefault(r["knob"], r)
    for r in rows:  # dev_* as accuracy_cost.py writes them, in units of the knob's accurate end
        top = by_knob_top[r["knob"]]
        for o in ca.OUTPUTS:
            x, t = float(r[o]), float(top[o])
            scale = max(abs(t), 1.0) if o == "bonds_broken" else abs(t)
            r[f"dev_{o}"] = str(abs(x - t) / scale)
    return rows


def trend_fails(rows):
    tops = {}
    for r in rows:
        tops.setdefault(r["knob"], r)
    try:
        ca.check_trends(ACC, rows, lambda o, k: tops[k])
    except AssertionError as e:
        return str(e)
    return None


def dashpot_fails(shares):
    """check_dashpot_share on time_scale 300, 1000, 3000 with these shares; None for a point
    whose sample failed in cycle 1 (E_d nan, as accuracy_cost.py writes it)."""
    by = {("time_scale", str(v)): {"E_d": "nan" if s is None else "1000.0",
                                   "dashpot_share": "nan" if s is None else str(s)}
          for v, s in zip(ACC["knobs"]["time_scale"], shares)}
    try:
        ca.check_dashpot_share(ACC, by)
    except AssertionError as e:
        return str(e)
    return None


def main():
    floor = ca.chaos_floor(ACC, table([1000.0, 1003.0, 1006.0]), "E_d")
    # the range over base 1000 and floors 1000.5, 999.5, 1000.2, not one floor run's |f - base|
    assert abs(floor - 1.0) < 1e-12, f"chaos floor {floor}, expected 1.0"
    # tolerance 2 x floor / 1000 = 2e-3; deviations 3e-3 -> 6e-3: grows, passes
    assert trend_fails(table([1000.0, 1003.0, 1006.0])) is None
    # 3e-3 -> 1.5e-3: shrinks by 1.5e-3 < 2e-3, within the scatter: passes
    assert trend_fails(table([1000.0, 1003.0, 1001.5])) is None
    # 5e-3 -> 1e-3: shrinks by 4e-3 > 2e-3: a real non-monotone trend, must fail
    msg = trend_fails(table([1000.0, 1005.0, 1001.0]))
    assert msg and "E_d along time_scale" in msg, f"a shrinking deviation passed: {msg}"
    # a table missing one floor run is refused, not checked with a smaller floor
    short = [r for r in table([1000.0, 1003.0, 1006.0]) if r["value"] != "0.003"]
    try:
        ca.chaos_floor(ACC, short, "E_d")
    except AssertionError:
        pass
    else:
        raise AssertionError("a table without the 3e-3 floor run was accepted")
    # dashpot share: rate x3.33 a step, so each step must grow it by x1.67 to x11.1
    assert dashpot_fails([0.01, 0.033, 0.11]) is None
    assert "1000 -> 3000" in (dashpot_fails([0.01, 0.033, 0.04]) or ""), "x1.2 for x3 in rate passed"
    # 3000 failed in cycle 1: left out, 300 -> 1000 still checked (and still able to fail)
    assert dashpot_fails([0.01, 0.033, None]) is None
    assert "300 -> 1000" in (dashpot_fails([0.01, 0.012, None]) or ""), "x1.2 passed beside a gap"
    # 1000 failed: 300 -> 3000 compared across the gap (rate x10: x5 to x100); x2 must fail
    assert dashpot_fails([0.01, None, 0.2]) is None
    assert "300 -> 3000" in (dashpot_fails([0.01, None, 0.02]) or ""), "x2 for x10 passed"
    # one point with a complete cycle leaves nothing to compare: refused, not passed
    assert "fewer than two" in (dashpot_fails([0.01, None, None]) or ""), "one point passed"
    print("check_accuracy trend check on synthetic tables: ok")


if __name__ == "__main__":
    main()
