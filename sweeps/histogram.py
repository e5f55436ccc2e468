"""The distribution figure: one histogram per summary figure, as SVG written here (the venv has no
plotting library; the figure needs bars, ticks and labels only)."""

import math
from xml.sax.saxutils import escape

import numpy as np

# (figure, axis label, factor from the figure's unit to the axis's)
PANELS = (
    ("displacement_m", "largest payload displacement from hover (cm)", 100.0),
    ("tilt_rad", "largest payload roll or pitch (deg)", 180.0 / math.pi),
    ("quad_tilt_deg", "largest quadrotor tilt from vertical (deg)", 1.0),
    ("tension_peak_N", "largest cable tension, in-step peak (N)", 1.0),
    ("tension_min_N", "smallest cable tension, step mean (N)", 1.0),
    ("slack_fraction", "steps with a cable below 0.1 N (%)", 100.0),
)
BINS = 20
W, H = 360, 230  # one panel (px)
PAD_L, PAD_R, PAD_T, PAD_B = 48, 14, 34, 42
COLS = 3


def nice_ticks(lo, hi, n=5):
    """About n round tick values covering [lo, hi]."""
    if hi <= lo:
        return [lo]
    raw = (hi - lo) / n
    mag = 10 ** math.floor(math.log10(raw))
    step = next(m * mag for m in (1, 2, 2.5, 5, 10) if m * mag >= raw)
    first = math.ceil(lo / step - 1e-9) * step
    return [first + k * step for k in range(int((hi - first) / step + 1e-9) + 1)]


def _fmt(x):
    return f"{x:.4g}"


def panel(values, label, x0, y0):
    """The SVG elements of one histogram whose top-left corner is (x0, y0)."""
    lo, hi = float(np.min(values)), float(np.max(values))
    if hi - lo < 1e-12 * max(1.0, abs(hi)):
        lo, hi = lo - 0.5 * max(abs(lo), 1e-3) * 0.01, hi + 0.5 * max(abs(hi), 1e-3) * 0.01
    counts, edges = np.histogram(values, bins=BINS, range=(lo, hi))
    pw, ph = W - PAD_L - PAD_R, H - PAD_T - PAD_B
    top = max(int(counts.max()), 1)
    sx = lambda v: x0 + PAD_L + (v - lo) / (hi - lo) * pw  # noqa: E731
    sy = lambda c: y0 + PAD_T + ph - c / top * ph  # noqa: E731
    med = float(np.median(values))
    out = [
        f'<text x="{x0 + W / 2}" y="{y0 + 14}" text-anchor="middle" font-size="12">{label}</text>',
        f'<text x="{x0 + W / 2}" y="{y0 + 27}" text-anchor="middle" font-size="10" fill="#555">'
        f"median {_fmt(med)}, range {_fmt(lo)} to {_fmt(hi)}</text>",
    ]
    for c, a, b in zip(counts, edges[:-1], edges[1:]):
        if c:
            out.append(
                f'<rect x="{sx(a):.2f}" y="{sy(c):.2f}" width="{max(sx(b) - sx(a) - 1, 0.5):.2f}" '
                f'height="{sy(0) - sy(c):.2f}" fill="#4878a8"/>'
            )
    out.append(f'<line x1="{sx(med):.2f}" x2="{sx(med):.2f}" y1="{sy(0)}" y2="{sy(top)}" stroke="#c03030" stroke-dasharray="4 3"/>')
    out.append(f'<path d="M{sx(lo)},{sy(top)} V{sy(0)} H{sx(hi)}" fill="none" stroke="#222"/>')
    for v in nice_ticks(lo, hi):
        out.append(f'<line x1="{sx(v):.2f}" x2="{sx(v):.2f}" y1="{sy(0)}" y2="{sy(0) + 4}" stroke="#222"/>')
        out.append(f'<text x="{sx(v):.2f}" y="{sy(0) + 15}" text-anchor="middle" font-size="10">{_fmt(v)}</text>')
    for c in nice_ticks(0, top, 4):
        if c == int(c):
            out.append(f'<text x="{sx(lo) - 5}" y="{sy(c) + 3:.2f}" text-anchor="end" font-size="10">{int(c)}</text>')
    out.append(f'<text x="{x0 + 12}" y="{y0 + PAD_T + ph / 2}" font-size="10" transform="rotate(-90 {x0 + 12} {y0 + PAD_T + ph / 2})" text-anchor="middle">runs</text>')
    return out


def svg(records, window, title):
    """The figure of `window`'s figures over `records` (runs that ended well)."""
    rows = math.ceil(len(PANELS) / COLS)
    width, height = COLS * W, rows * H + 30
    parts = [
        f'<svg xmlns="http://www.w3.org/2000/svg" width="{width}" height="{height}" '
        f'viewBox="0 0 {width} {height}" font-family="sans-serif">',
        f'<rect width="{width}" height="{height}" fill="white"/>',
        f'<text x="{width / 2}" y="20" text-anchor="middle" font-size="14">{escape(title)}: per-run figures '
        f"(dashed: median)</text>",
    ]
    for k, (figure, label, factor) in enumerate(PANELS):
        values = np.array([r["figures"][window][figure] for r in records]) * factor
        parts += panel(values, label, (k % COLS) * W, 30 + (k // COLS) * H)
    parts.append("</svg>\n")
    return "\n".join(parts)
