// Keyboard and gamepad to the five command axes in the scope frame: (advance, right, up, tilt up, turn right),
// each in [-1, 1]; the server maps them onto the env's Box(-1, 1, (5,)) action (app/trial.py).
export const KEYS = {
  KeyW: [0, 1], KeyS: [0, -1], KeyD: [1, 1], KeyA: [1, -1], KeyR: [2, 1], KeyF: [2, -1],
  ArrowUp: [3, 1], ArrowDown: [3, -1], ArrowRight: [4, 1], ArrowLeft: [4, -1],
};
export const DEAD_ZONE = 0.15;

export class Input {
  constructor(onChange) {
    this.down = new Set();
    this.shift = false;
    this.onChange = onChange;
    this.mode = 'keyboard';
    this.padAxes = [0, 0, 0, 0, 0];
    window.addEventListener('keydown', (e) => this.key(e, true));
    window.addEventListener('keyup', (e) => this.key(e, false));
    window.addEventListener('blur', () => { this.down.clear(); this.onChange(this.axes(), performance.timeOrigin + performance.now()); });
  }

  key(e, isDown) {
    if (e.target && (e.target.tagName === 'INPUT' || e.target.tagName === 'SELECT')) return;
    this.shift = e.shiftKey;
    if (!(e.code in KEYS)) return;
    e.preventDefault();
    if (isDown === this.down.has(e.code)) return; // auto-repeat
    if (isDown) this.down.add(e.code); else this.down.delete(e.code);
    this.onChange(this.axes(), performance.timeOrigin + e.timeStamp);
  }

  keyboardAxes() {
    const a = [0, 0, 0, 0, 0];
    for (const code of this.down) { const [i, s] = KEYS[code]; a[i] += s; }
    const scale = this.shift ? 0.5 : 1;
    return a.map((v) => Math.max(-1, Math.min(1, v)) * scale);
  }

  pad() {
    const pads = navigator.getGamepads ? navigator.getGamepads() : [];
    for (const p of pads) if (p && p.connected) return p;
    return null;
  }

  static dead(v) {
    return Math.abs(v) < DEAD_ZONE ? 0 : Math.sign(v) * (Math.abs(v) - DEAD_ZONE) / (1 - DEAD_ZONE);
  }

  // poll the gamepad once per drawn frame; returns true if its axes changed
  pollPad() {
    const p = this.pad();
    if (!p) return false;
    const ax = (i) => (p.axes.length > i ? Input.dead(p.axes[i]) : 0);
    const btn = (i) => (p.buttons.length > i && p.buttons[i].pressed ? 1 : 0);
    const next = [-ax(1), ax(0), btn(5) - btn(4), -ax(3), ax(2)];
    const changed = next.some((v, i) => Math.abs(v - this.padAxes[i]) > 0.02);
    this.padAxes = next;
    return changed;
  }

  axes() {
    const k = this.keyboardAxes();
    if (this.mode !== 'gamepad') return k;
    return k.map((v, i) => Math.max(-1, Math.min(1, v + this.padAxes[i])));
  }
}
