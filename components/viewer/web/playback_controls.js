// Bag playback bar driven by icosa.Playback messages. Hidden in live mode.
// The server is the source of truth for position and play state; the bar
// only sends icosa.seek / icosa.play / icosa.pause requests.

const SEEK_HOLD_MS = 800; // ignore stale positions right after a seek

function fmtTime(s) {
  if (!Number.isFinite(s)) s = 0;
  const m = Math.floor(s / 60);
  const sec = s - m * 60;
  return `${m}:${sec.toFixed(1).padStart(4, '0')}`;
}

export class PlaybackControls {
  /**
   * @param {HTMLElement} root  container (shown only in bag mode)
   * @param {(msg:object) => boolean} send  sends a JSON text op to the server
   */
  constructor(root, send) {
    this.root = root;
    this.send = send;
    this.button = root.querySelector('#pb-play');
    this.slider = root.querySelector('#pb-slider');
    this.label = root.querySelector('#pb-time');
    this.bagLabel = root.querySelector('#pb-bag');
    this.state = { mode: 'live', playing: false, duration_s: 0, position_s: 0 };
    this.dragging = false;
    this.holdUntil = 0;

    this.slider.addEventListener('input', () => {
      this.dragging = true;
      this._showTime(Number(this.slider.value));
    });
    this.slider.addEventListener('change', () => {
      this.dragging = false;
      const p = Number(this.slider.value);
      this.send({ op: 'icosa.seek', position_s: p });
      this.holdUntil = performance.now() + SEEK_HOLD_MS;
      this._showTime(p);
    });
    this.button.addEventListener('click', () => {
      const op = this.state.playing ? 'icosa.pause' : 'icosa.play';
      if (this.send({ op })) {
        // Optimistic flip; the next playback message confirms or corrects it.
        this.state.playing = !this.state.playing;
        this._showButton();
      }
    });
    this.update(null);
  }

  /** Applies an icosa.Playback message (null = no playback info yet). */
  update(pb) {
    if (!pb) {
      this.root.hidden = true;
      return;
    }
    this.state = { ...this.state, ...pb };
    const bag = pb.mode === 'bag';
    this.root.hidden = !bag;
    if (!bag) return;
    const d = Math.max(0, Number(pb.duration_s) || 0);
    this.slider.max = String(d);
    if (!this.dragging && performance.now() >= this.holdUntil) {
      this.slider.value = String(Math.min(d, Math.max(0, Number(pb.position_s) || 0)));
      this._showTime(Number(this.slider.value));
    }
    if (this.bagLabel) {
      const name = String(pb.bag || '');
      this.bagLabel.textContent = name.split('/').pop();
      this.bagLabel.title = name;
    }
    this._showButton();
  }

  _showTime(p) {
    const rate = Number(this.state.rate);
    const r = Number.isFinite(rate) && rate !== 1 ? ` x${rate}` : '';
    this.label.textContent = `${fmtTime(p)} / ${fmtTime(Number(this.state.duration_s))}${r}`;
  }

  _showButton() {
    this.button.textContent = this.state.playing ? '❚❚ pause' : '▶ play';
  }
}
