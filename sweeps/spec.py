"""The sweep spec (JSON) and the runs it expands to.

    {
      "system": "../../dist/ClosedLoop/ClosedLoop.ssd",   relative to the spec's folder
      "algorithm": "gauss-seidel",                        cosim's --algorithm (default gauss-seidel)
      "step": 0.002,                                      cosim's --step (s); default the system's
      "stop_time": 45,                                    s; default the disturbance schedule's end
      "disturbances": {"only": ["D3", "D4"]},             the seeded schedule; null: no disturbance input
      "seeds": {"first": 0, "count": 200},                or a list of integers
      "set": {"plant.cable.model": 1},                    start values of every run (cosim --set)
      "grid": {"plant.cable.model": [0, 1]},              start values varied: every combination x every seed
      "keep_csv": false                                   keep each run's CSV in OUT/runs/
    }

Runs are numbered in a fixed order (grid combinations in the order of their keys, then seeds), so
a run's number, seed and values are the same on every machine.
"""

import dataclasses
import itertools
import json
import pathlib

KNOWN = {"system", "algorithm", "step", "stop_time", "disturbances", "seeds", "set", "grid", "keep_csv"}
SEQUENCES = ("D1", "D2", "D3", "D4")


class SpecError(ValueError):
    """A spec that cannot be run; the message names the key."""


@dataclasses.dataclass(frozen=True)
class Run:
    """One `cosim run` of a sweep: its number, its seed and its start values (name -> text)."""

    index: int
    seed: int
    values: tuple

    def start_values(self):
        return dict(self.values)


@dataclasses.dataclass(frozen=True)
class Spec:
    system: str
    algorithm: str
    step: object
    stop_time: object
    only: object
    seeds: tuple
    fixed: tuple
    grid: tuple
    keep_csv: bool

    def runs(self):
        """Every run, numbered: each grid combination with each seed."""
        names = [name for name, _ in self.grid]
        combos = itertools.product(*(values for _, values in self.grid))
        pairs = itertools.product(combos, self.seeds)
        return [
            Run(index=i, seed=seed, values=self.fixed + tuple(zip(names, combo)))
            for i, (combo, seed) in enumerate(pairs)
        ]

    def varied(self):
        """The names of the start values the grid varies (columns of the table)."""
        return [name for name, _ in self.grid]


def value_text(name, value):
    """A start value as cosim's --set reads it."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, (int, float, str)):
        return str(value)
    raise SpecError(f"{name}: {value!r} is not a number, boolean or string")


def _seeds(raw):
    if isinstance(raw, dict):
        first, count = raw.get("first", 0), raw.get("count")
        if not isinstance(first, int) or not isinstance(count, int) or count < 1:
            raise SpecError('seeds: {"first": integer, "count": integer >= 1}')
        return tuple(range(first, first + count))
    if isinstance(raw, list) and raw and all(isinstance(s, int) and s >= 0 for s in raw):
        return tuple(raw)
    raise SpecError("seeds: a non-empty list of integers >= 0, or {first, count}")


def _only(raw):
    if raw is None:
        return None
    only = raw.get("only", list(SEQUENCES)) if isinstance(raw, dict) else None
    if not isinstance(only, list) or not only or any(s not in SEQUENCES for s in only):
        raise SpecError(f"disturbances: {{\"only\": a non-empty list of {', '.join(SEQUENCES)}}} or null")
    return tuple(only)


def parse(raw, base):
    """The Spec of a decoded JSON object; paths relative to `base`."""
    if not isinstance(raw, dict):
        raise SpecError("a spec is a JSON object")
    unknown = sorted(set(raw) - KNOWN)
    if unknown:
        raise SpecError(f"unknown key(s) {', '.join(unknown)} (known: {', '.join(sorted(KNOWN))})")
    if "system" not in raw or not isinstance(raw["system"], str):
        raise SpecError("system: the path of an .ssd (relative to the spec's folder)")
    grid = raw.get("grid", {})
    if not isinstance(grid, dict) or any(not isinstance(v, list) or not v for v in grid.values()):
        raise SpecError("grid: an object of start-value names to non-empty lists")
    fixed = raw.get("set", {})
    if not isinstance(fixed, dict):
        raise SpecError("set: an object of start-value names to values")
    stop_time = raw.get("stop_time")
    only = _only(raw.get("disturbances", {"only": list(SEQUENCES)}))
    if stop_time is None and only is None:
        raise SpecError("stop_time: needed when there is no disturbance schedule to end the run")
    return Spec(
        system=str((base / raw["system"]).resolve()),
        algorithm=raw.get("algorithm", "gauss-seidel"),
        step=raw.get("step"),
        stop_time=stop_time,
        only=only,
        seeds=_seeds(raw.get("seeds", [0])),
        fixed=tuple((k, value_text(k, v)) for k, v in fixed.items()),
        grid=tuple((k, tuple(value_text(k, v) for v in vs)) for k, vs in grid.items()),
        keep_csv=bool(raw.get("keep_csv", False)),
    )


def load(path):
    """The Spec in the JSON file `path`."""
    path = pathlib.Path(path)
    try:
        raw = json.loads(path.read_text())
    except (OSError, ValueError) as e:
        raise SpecError(f"{path}: {e}") from e
    return parse(raw, path.parent)
