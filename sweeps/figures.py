"""A run's summary figures, read from its result CSV (the definitions of `cargo xtask demo`'s
disturbance summary, xtask/src/loop_summary.rs `disturbed`).

Per window of time (the whole disturbed part of the run, from the first sequence's start to the
end, and each sequence from its start to its end):

- displacement_m: the largest |p - p_hover| of the payload's centre of mass (m, F_W), p_hover the
  payload's position at the first sequence's start (the hover point);
- tilt_rad: the payload's largest |roll| or |pitch| (rad);
- quad_tilt_deg: the largest tilt of any quadrotor from vertical (deg): the angle between its body z
  and world z, acos(1 - 2 (x^2 + y^2)) of its quaternion (w, x, y, z);
- tension_peak_N: the largest in-step tension of any cable (N);
- tension_min_N: the smallest step-mean tension of any cable (N);
- slack_fraction: the share of the window's steps with a cable below t_min = 0.1 N (Eq. 22).
"""

import numpy as np

FIGURES = ("displacement_m", "tilt_rad", "quad_tilt_deg", "tension_peak_N", "tension_min_N", "slack_fraction")
T_MIN = 0.1  # N, Eq. 22's lower bound: a cable below it counts as slack
PLANT = "plant"


def variables(m):
    """The columns the figures need, as `cosim run --output-variables` takes them."""
    names = [f"{PLANT}.truth.payload.{what}[{k}]" for k in (1, 2, 3) for what in ("p", "rpy")]
    for i in range(1, m + 1):
        names += [f"{PLANT}.cable[{i}].tension", f"{PLANT}.cable[{i}].tension_peak"]
        names += [f"{PLANT}.truth.quad[{i}].q[{k}]" for k in (1, 2, 3, 4)]
    return names


def read_csv(path):
    """The result CSV as {column name: array}."""
    with open(path) as f:
        header = [name.strip().strip('"') for name in f.readline().split(",")]
        data = np.loadtxt(f, delimiter=",", ndmin=2)
    if data.shape[1] != len(header):
        raise ValueError(f"{path}: {len(header)} names but {data.shape[1]} columns")
    return {name: data[:, j] for j, name in enumerate(header)}


def _window(c, m, p0, rows):
    p = np.stack([c[f"{PLANT}.truth.payload.p[{k}]"][rows] for k in (1, 2, 3)], axis=1)
    roll, pitch = (np.abs(c[f"{PLANT}.truth.payload.rpy[{k}]"][rows]) for k in (1, 2))
    mean = np.stack([c[f"{PLANT}.cable[{i}].tension"][rows] for i in range(1, m + 1)], axis=1)
    peak = np.stack([c[f"{PLANT}.cable[{i}].tension_peak"][rows] for i in range(1, m + 1)], axis=1)
    xy = np.stack(
        [c[f"{PLANT}.truth.quad[{i}].q[2]"][rows] ** 2 + c[f"{PLANT}.truth.quad[{i}].q[3]"][rows] ** 2
         for i in range(1, m + 1)],
        axis=1,
    )
    quad_tilt = np.degrees(np.arccos(np.clip(1.0 - 2.0 * xy, -1.0, 1.0)))
    return {
        "displacement_m": float(np.max(np.linalg.norm(p - p0, axis=1))),
        "tilt_rad": float(max(np.max(roll), np.max(pitch))),
        "quad_tilt_deg": float(np.max(quad_tilt)),
        "tension_peak_N": float(np.max(peak)),
        "tension_min_N": float(np.min(mean)),
        "slack_fraction": float(np.mean(np.any(mean < T_MIN, axis=1))),
    }


def summary(path, m, sequences, stop_time):
    """{window: {figure: value}} of the run in `path`: "disturbed" and one per sequence the run
    reached (sequences: [(name, start, end)] in s)."""
    c = read_csv(path)
    t = c["time"]
    t_hover = sequences[0][1] if sequences else 0.0
    j0 = int(np.flatnonzero(t <= t_hover)[-1])
    p0 = np.array([c[f"{PLANT}.truth.payload.p[{k}]"][j0] for k in (1, 2, 3)])
    # A run that stops early has the sequences it reached, up to its end.
    reached = [(n, a, min(b, stop_time), b > stop_time) for n, a, b in sequences if a < stop_time]
    windows = [("disturbed", t_hover, stop_time, True)] + reached
    out = {}
    for name, a, b, closed in windows:
        rows = (t >= a) & ((t <= b) if closed else (t < b)) & (t > 0.0)
        if not rows.any():
            raise ValueError(f"{path}: no rows in {name} [{a}, {b}] s")
        out[name] = _window(c, m, p0, rows)
    return out
