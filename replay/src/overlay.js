// The HTML over the canvas: the time, the DIB state (Eq. 33-34 ratios and blocked flags), the haptic
// force on the operator's device (N, F_W) and the player's controls.

const RATIO_FULL = 1.5; // a ratio bar's full width; 1 (not blocked) is marked

function bar(id, label) {
  return `<div class="row"><span class="label">${label}</span>
    <span class="bar"><span class="fill" id="${id}-fill"></span><span class="one"></span></span>
    <span class="value" id="${id}-value"></span></div>`;
}

function flag(id, label) {
  return `<div class="row"><span class="lamp" id="${id}"></span><span class="label">${label}</span></div>`;
}

/** Builds the overlay panels into `root`; returns `show(frames, k)` that writes frame k into them. */
export function overlay(root, data) {
  const f = data.frames;
  const panel = document.createElement('div');
  panel.id = 'state';
  let html = `<div class="title">${data.run}</div><div class="row"><span class="label">t</span><span id="time-value"></span></div>`;
  if (f.dib) {
    html += '<div class="section">dynamic input boundary</div>';
    html += flag('blocked-trn', 'translation blocked') + flag('blocked-rot', 'rotation blocked');
    html += bar('ratio-trn', 'ratio trn (Eq. 33)') + bar('ratio-rot', 'ratio rot (Eq. 34)');
  }
  if (f.haptic) {
    html += '<div class="section">haptic force on the device (N)</div>';
    html += bar('haptic', '|tau_HD|');
    html += '<div class="row"><span class="label">x, y, z</span><span id="haptic-xyz"></span></div>';
  }
  panel.innerHTML = html;
  root.appendChild(panel);
  const el = (id) => document.getElementById(id);
  const setBar = (id, v, full, text) => {
    el(`${id}-fill`).style.width = `${Math.min(Math.max(v / full, 0), 1) * 100}%`;
    el(`${id}-value`).textContent = text;
  };
  return (k) => {
    el('time-value').textContent = `${f.t[k].toFixed(2)} s of ${f.t.at(-1).toFixed(2)} s`;
    if (f.dib) {
      const d = f.dib;
      el('blocked-trn').classList.toggle('on', d.blocked_trn[k] > 0.5);
      el('blocked-rot').classList.toggle('on', d.blocked_rot[k] > 0.5);
      setBar('ratio-trn', d.ratio_trn[k], RATIO_FULL, d.ratio_trn[k].toFixed(3));
      setBar('ratio-rot', d.ratio_rot[k], RATIO_FULL, d.ratio_rot[k].toFixed(3));
    }
    if (f.haptic) {
      const h = f.haptic.slice(3 * k, 3 * k + 3);
      const norm = Math.hypot(...h);
      setBar('haptic', norm, data.haptic_scale, `${norm.toFixed(3)} N`);
      el('haptic-xyz').textContent = h.map((v) => v.toFixed(3)).join(', ');
    }
  };
}

/** The play/pause button and the time slider (one step a frame); `onSeek(k)` on every move. */
export function controls(root, n, onSeek, onPlay) {
  const bar = document.createElement('div');
  bar.id = 'controls';
  bar.innerHTML = `<button id="play" type="button">play</button>
    <input id="slider" type="range" min="0" max="${n - 1}" step="1" value="0">
    <label><input id="follow" type="checkbox" checked> follow the payload</label>`;
  root.appendChild(bar);
  const slider = document.getElementById('slider');
  const play = document.getElementById('play');
  slider.addEventListener('input', () => onSeek(Number(slider.value)));
  play.addEventListener('click', () => onPlay());
  return {
    slider,
    follow: document.getElementById('follow'),
    setPlaying(playing) {
      play.textContent = playing ? 'pause' : 'play';
    },
  };
}
