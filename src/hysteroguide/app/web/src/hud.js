// What is drawn over the endoscope view: the force gauge with the instructor's zones, the direction arrow,
// the message, the step score and (research view) the critic; plus the force tone (Web Audio) and gamepad
// rumble at red. Every element can be toggled; the trial's cue set (fading schedule) decides what is shown.
const ZONE_COLOURS = { green: '#2ca02c', amber: '#e0a100', red: '#d62728', stop: '#6b0000' };
const $ = (id) => document.getElementById(id);
const FEATURE_NAMES = { force_n: 'force', force_rate_n_s: 'force rising', speed_mm_s: 'speed', offset_mm: 'off centre',
  heading_deg: 'heading' };

export class Hud {
  constructor(scene) {
    this.zones = scene.zones_n;
    this.gaugeMax = Math.max(6, scene.zones_n.red * 1.2);
    this.toggles = { arrow: true, message: true, score: true, sound: true };
    this.audio = null;
    this.lastBeep = 0;
    this.research = false;
    this.drawZones(scene.zones_n.amber * 0.2);
  }

  drawZones(greenMax) {
    const z = this.zones, m = this.gaugeMax;
    const pct = (v) => `${Math.min(100, (100 * v) / m).toFixed(1)}%`;
    $('gauge-zones').style.background = `linear-gradient(to top, ${ZONE_COLOURS.green} 0 ${pct(greenMax)}, `
      + `${ZONE_COLOURS.amber} ${pct(greenMax)} ${pct(z.amber)}, ${ZONE_COLOURS.red} ${pct(z.amber)} ${pct(z.red)}, `
      + `${ZONE_COLOURS.stop} ${pct(z.red)} 100%)`;
  }

  startAudio() {
    if (this.audio || !window.AudioContext) return;
    try { this.audio = new AudioContext(); } catch (e) { this.audio = null; }
  }

  beep(freq, dur) {
    const ctx = this.audio;
    if (!ctx) return;
    const osc = ctx.createOscillator(), gain = ctx.createGain();
    osc.frequency.value = freq;
    gain.gain.setValueAtTime(0.0001, ctx.currentTime);
    gain.gain.exponentialRampToValueAtTime(0.15, ctx.currentTime + 0.01);
    gain.gain.exponentialRampToValueAtTime(0.0001, ctx.currentTime + dur);
    osc.connect(gain).connect(ctx.destination);
    osc.start(); osc.stop(ctx.currentTime + dur + 0.02);
  }

  // tone whose rate rises above amber: silent in green, 2/s at amber, 5/s at red, continuous at stop
  tone(zone, force, now) {
    if (!this.toggles.sound || !this.audio || zone === 'green') return;
    const rate = zone === 'amber' ? 2 : zone === 'red' ? 5 : 12;
    if (now - this.lastBeep >= 1000 / rate) {
      this.lastBeep = now;
      this.beep(440 + 80 * Math.min(force, 8), zone === 'stop' ? 0.07 : 0.05);
    }
  }

  rumble(zone, pad) {
    if (!pad || !pad.vibrationActuator || (zone !== 'red' && zone !== 'stop')) return;
    try {
      pad.vibrationActuator.playEffect('dual-rumble', { duration: 80, strongMagnitude: zone === 'stop' ? 1.0 : 0.5,
        weakMagnitude: 0.3 });
    } catch (e) { /* not supported */ }
  }

  update(h, pad) {
    const g = h.guidance;
    const force = h.force_n;
    const zone = g ? g.zone : 'green';
    const showZone = !g || g.show_zone;
    $('gauge').classList.toggle('hidden', !showZone);
    $('gauge-fill').style.height = `${Math.min(100, (100 * force) / this.gaugeMax).toFixed(1)}%`;
    $('gauge-fill').style.background = ZONE_COLOURS[zone] || '#888';
    $('gauge-text').textContent = `${force.toFixed(1)} N`;
    $('gauge-zone').textContent = zone;
    $('gauge-zone').style.background = ZONE_COLOURS[zone] || '#888';
    $('gauge').dataset.zone = zone;
    if (g) this.drawZones(Math.max(0, Math.min(g.green_max_n, this.zones.amber)));
    if (showZone) { this.tone(zone, force, performance.now()); this.rumble(zone, pad); }

    const arrow = $('arrow');
    const showArrow = !!(g && g.arrow.shown && this.toggles.arrow);
    arrow.classList.toggle('hidden', !showArrow);
    if (showArrow) {
      const [x, y] = g.arrow.image;
      const lateral = Math.hypot(x, y) > 1e-6;
      arrow.classList.toggle('axial-only', !lateral);
      arrow.style.transform = `translate(-50%, -50%) rotate(${(-Math.atan2(y, x) * 180) / Math.PI}deg)`;
      $('arrow-axial').textContent = g.arrow.axial;
      $('arrow-axial').style.transform = `rotate(${(Math.atan2(y, x) * 180) / Math.PI}deg)`;
    }
    const msg = $('message');
    const showMsg = !!(g && g.message && this.toggles.message);
    msg.classList.toggle('hidden', !showMsg);
    if (showMsg) {
      msg.textContent = g.message.text;
      msg.title = `rule: ${g.message.rule}`;
      msg.dataset.key = g.message.key;
      if (this.research) msg.textContent += ` — ${g.message.rule}`;
    }
    const sc = $('score');
    const showScore = !!(g && this.toggles.score && h.cues !== 'none' && h.cues !== 'force_only');
    sc.classList.toggle('hidden', !showScore);
    if (showScore) {
      $('score-value').textContent = Math.round(g.score);
      sc.style.borderColor = ZONE_COLOURS[g.score_band] || '#888';
      $('score-cause').textContent = g.score_cause ? ` ${FEATURE_NAMES[g.score_cause] || g.score_cause}` : '';
    }
    const cr = $('critic');
    const critic = g && g.critic;
    cr.classList.toggle('hidden', !(this.research && critic));
    if (this.research && critic) {
      cr.textContent = critic.gated ? `critic: no opinion (${critic.reason || 'out of distribution'})`
        : `critic: z ${critic.z !== undefined && critic.z !== null ? Math.round(critic.z) : '?'}`;
    }
  }
}
