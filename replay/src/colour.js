// Cable tension -> colour, and the legend that states the scale (N).
import { Color } from 'three';

// Stops of the scale over [0, 1] of the legend's range: slack blue, nominal green, high red.
const STOPS = [
  [0.0, new Color(0x2c7bb6)],
  [0.25, new Color(0x00a884)],
  [0.5, new Color(0xffd21f)],
  [0.75, new Color(0xf46d43)],
  [1.0, new Color(0xb2182b)],
];

/** The colour of tension `t` (N) on a scale from 0 to `max` (N); above `max` the top colour. */
export function tensionColour(t, max, out = new Color()) {
  const u = Math.min(Math.max(t / max, 0), 1);
  for (let k = 1; k < STOPS.length; k++) {
    const [u1, c1] = STOPS[k];
    if (u <= u1) {
      const [u0, c0] = STOPS[k - 1];
      return out.copy(c0).lerp(c1, (u - u0) / (u1 - u0));
    }
  }
  return out.copy(STOPS[STOPS.length - 1][1]);
}

/** A vertical legend element: the gradient from 0 to `max` N with ticks and Eq. 22's bounds marked. */
export function legend(max, bounds) {
  const box = document.createElement('div');
  box.id = 'legend';
  const stops = STOPS.map(([u, c]) => `#${c.getHexString()} ${(100 * (1 - u)).toFixed(0)}%`);
  const ticks = [0, 0.25, 0.5, 0.75, 1]
    .map((u) => `<span class="tick" style="top:${100 * (1 - u)}%">${(u * max).toFixed(1)}</span>`)
    .join('');
  const marks = bounds
    .map((b) => `<span class="bound" style="top:${100 * (1 - b / max)}%"><span>${b} N</span></span>`)
    .join('');
  box.innerHTML = `<div class="title">cable tension (N)</div>
    <div class="bar" style="background:linear-gradient(${stops.reverse().join(',')})">${ticks}${marks}</div>`;
  return box;
}
