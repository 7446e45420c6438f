// The metric curves C, M, E of every run (metrics.csv) on a 2-D canvas, with a cursor at the time.

const CURVES = [['C', '#1f77b4'], ['M', '#2ca02c'], ['E', '#d62728']];
const DASHES = [[], [6, 4], [2, 3], [8, 3, 2, 3]];

export function drawMetrics(canvas, runs, time, endTime) {
  const ctx = canvas.getContext('2d');
  const w = canvas.width, h = canvas.height;
  const pad = { l: 40, r: 10, t: 8, b: 22 };
  ctx.clearRect(0, 0, w, h);
  ctx.fillStyle = '#fff';
  ctx.fillRect(0, 0, w, h);
  const x = (t) => pad.l + (w - pad.l - pad.r) * (endTime > 0 ? t / endTime : 0);
  const y = (v) => h - pad.b - (h - pad.t - pad.b) * v;
  ctx.strokeStyle = '#999';
  ctx.fillStyle = '#333';
  ctx.font = '11px sans-serif';
  ctx.beginPath();
  ctx.moveTo(pad.l, pad.t);
  ctx.lineTo(pad.l, h - pad.b);
  ctx.lineTo(w - pad.r, h - pad.b);
  ctx.stroke();
  for (const v of [0, 0.5, 1]) ctx.fillText(v.toFixed(1), 8, y(v) + 4);
  ctx.fillText(`${endTime.toFixed(0)} s`, w - pad.r - 40, h - 6);
  runs.forEach((run, r) => {
    const m = run.metrics.columns;
    for (const [name, color] of CURVES) {
      if (!m[name]) continue;
      ctx.strokeStyle = color;
      ctx.setLineDash(DASHES[r % DASHES.length]);
      ctx.beginPath();
      m.time_s.forEach((t, i) => {
        const v = Number.isFinite(m[name][i]) ? m[name][i] : 0;
        if (i === 0) ctx.moveTo(x(t), y(v));
        else ctx.lineTo(x(t), y(v));
      });
      ctx.stroke();
    }
  });
  ctx.setLineDash([]);
  let lx = pad.l + 8;
  for (const [name, color] of CURVES) {
    ctx.fillStyle = color;
    ctx.fillText(name, lx, pad.t + 10);
    lx += 18;
  }
  ctx.fillStyle = '#333';
  runs.forEach((run, r) => {
    ctx.strokeStyle = '#333';
    ctx.setLineDash(DASHES[r % DASHES.length]);
    ctx.beginPath();
    ctx.moveTo(lx + 4, pad.t + 6);
    ctx.lineTo(lx + 24, pad.t + 6);
    ctx.stroke();
    ctx.fillText(run.name, lx + 28, pad.t + 10);
    lx += 36 + ctx.measureText(run.name).width;
  });
  ctx.setLineDash([]);
  ctx.strokeStyle = '#000';
  ctx.beginPath();
  ctx.moveTo(x(time), pad.t);
  ctx.lineTo(x(time), h - pad.b);
  ctx.stroke();
}
