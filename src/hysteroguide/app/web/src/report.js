// The end of a trial: its assessment (the data of `hysteroguide assess`, rendered in the page) and the session's
// learning curve, with no-cue probe trials marked.
const $ = (id) => document.getElementById(id);
const NAMES = {
  max_force_N: ['peak force', 'N'], integral_force_Ns: ['integral force', 'N·s'], force_fft: ['force FFT 1–13 Hz', ''],
  execution_time_s: ['time', 's'], path_length_mm: ['path length', 'mm'], smoothness: ['smoothness (SPARC)', ''],
  idle_time_s: ['idle time', 's'],
};
const CAUSES = { force_n: 'force', force_rate_n_s: 'force rising fast', speed_mm_s: 'speed', offset_mm: 'off the centre line',
  heading_deg: 'heading off the canal' };
const esc = (s) => String(s).replace(/[&<>"']/g, (c) => ({ '&': '&amp;', '<': '&lt;', '>': '&gt;', '"': '&quot;', "'": '&#39;' }[c]));
const fmt = (v, d = 2) => (v === null || v === undefined || Number.isNaN(v) ? '–' : Number(v).toFixed(d));

export function showAssessment(msg) {
  const a = msg.assessment;
  $('end-title').textContent = `Trial ${msg.trial ?? ''}: ${msg.outcome.replace(/_/g, ' ')}`;
  const body = $('end-body');
  if (!a) {
    body.innerHTML = `<p class="error">${esc(msg.error || 'no assessment')}</p>`;
  } else {
    const rows = Object.entries(a.metrics).map(([k, m]) => {
      const [name, unit] = NAMES[k] || [k, ''];
      return `<tr class="band-${esc(m.band)}"><th>${esc(name)}</th><td>${fmt(m.value)} ${unit}</td>`
        + `<td>${m.percentile === null ? '–' : `P${Math.round(m.percentile)}`}</td><td>${esc(m.band)}</td>`
        + `<td>${fmt(m.cohort_median)}</td></tr>`;
    }).join('');
    const zones = Object.entries(a.force_zones_s).map(([z, s]) => `<span class="zone zone-${z}">${z} ${fmt(s, 1)} s</span>`).join(' ');
    const worst = (a.worst_moments || []).map((w) => `<li>at ${fmt(w.t_s, 1)} s: ${esc(CAUSES[w.cause] || String(w.cause).replace(/_/g, ' '))}</li>`).join('');
    const tips = (a.tips || []).map((t) => `<li>${esc(t)}</li>`).join('');
    const like = a.expert_likeness === null || a.expert_likeness === undefined ? 'not available'
      : `${Math.round(100 * a.expert_likeness)} %`;
    body.innerHTML = `<table class="metrics"><tr><th>metric</th><th>you</th><th>among experts</th><th>band</th>`
      + `<th>expert median</th></tr>${rows}</table>`
      + `<p>Force zones: ${zones}; red spells ${a.red_events.count}, stops ${a.stop_events.count}.</p>`
      + (worst ? `<p>Worst moments:</p><ol>${worst}</ol>` : '')
      + (tips ? `<p>Tips:</p><ul class="tips">${tips}</ul>` : '')
      + `<p class="small">Expert-likeness: ${esc(like)}. Expert figures are from the synthetic expert cohort.</p>`;
  }
  const link = $('report-link');
  if (msg.files && msg.files.assessment_html) { link.href = msg.files.assessment_html; link.classList.remove('hidden'); }
  else link.classList.add('hidden');
  drawCurve(msg.summary || []);
}

export function drawCurve(summary) {
  const c = $('curve');
  const ctx = c.getContext('2d');
  ctx.clearRect(0, 0, c.width, c.height);
  ctx.fillStyle = '#fff'; ctx.fillRect(0, 0, c.width, c.height);
  const pts = summary.filter((s) => s.integral_force_Ns !== null && s.integral_force_Ns !== undefined);
  ctx.fillStyle = '#333'; ctx.font = '12px sans-serif';
  if (!pts.length) { ctx.fillText('no finished trials yet', 20, 90); return; }
  const maxY = Math.max(...pts.map((s) => s.integral_force_Ns)) * 1.15 || 1;
  const n = Math.max(...pts.map((s) => s.trial));
  const x0 = Math.min(...pts.map((s) => s.trial));
  const X = (t) => 40 + ((t - x0) / Math.max(1, n - x0)) * (c.width - 60);
  const Y = (v) => c.height - 25 - (v / maxY) * (c.height - 45);
  ctx.strokeStyle = '#999'; ctx.beginPath(); ctx.moveTo(40, 10); ctx.lineTo(40, c.height - 25); ctx.lineTo(c.width - 10, c.height - 25); ctx.stroke();
  ctx.fillText('F_i (N·s)', 4, 12); ctx.fillText('trial', c.width - 40, c.height - 8);
  ctx.strokeStyle = '#4a6fa5'; ctx.beginPath();
  pts.forEach((s, i) => { const x = X(s.trial), y = Y(s.integral_force_Ns); if (i) ctx.lineTo(x, y); else ctx.moveTo(x, y); });
  ctx.stroke();
  for (const s of pts) {
    const x = X(s.trial), y = Y(s.integral_force_Ns);
    ctx.fillStyle = s.outcome === 'success' ? '#2ca02c' : '#d62728';
    ctx.beginPath();
    if (s.probe) { ctx.moveTo(x, y - 6); ctx.lineTo(x + 6, y); ctx.lineTo(x, y + 6); ctx.lineTo(x - 6, y); }
    else ctx.arc(x, y, 4, 0, 2 * Math.PI);
    ctx.fill();
    ctx.fillStyle = '#333'; ctx.fillText(String(s.trial), x - 3, c.height - 12);
  }
}
