// The page's view mode (`ilosa view --run RUN_DIR`): plays a recorded run with a time slider,
// play / pause and speed. Frames come from GET /api/frame?row=N (one request at a time, the
// newest wanted row next), drawn by the same applyFrame as the live stream.

// The panel's rows for a recorded frame.
export function viewPanelRows(s, fmt, summary) {
  return [
    ['run', summary.run + ' (' + summary.task + ')'], ['t', fmt(s.t, 2) + ' s, row ' + s.row + ' of ' + summary.rows],
    ['episode', s.phase + ' ' + s.episode], ['database', summary.n_data + ' points (saved model)'],
    ['TCP', fmt(s.tcp)], ['Δx', fmt(s.attractor_distance)], ['K (N/m)', fmt(s.stiffness, 0)],
    ['variance', (s.variance / s.prior_variance * 100).toFixed(0) + ' % of prior'],
    ['teleop u', fmt(s.teleop, 2) + (s.goal ? ' (goal)' : '')], ['contact f', fmt(s.contact_force, 1) + ' N'],
    ['push', fmt(s.disturbance, 1) + ' N'],
  ];
}

export function startPlayback(summary, { applyFrame, withToken, probe, $ }) {
  $('mode').textContent = 'view';
  $('buttons').hidden = true;
  document.querySelector('#panel details').hidden = true;
  $('playback').hidden = false;
  const slider = $('slider'), play = $('play'), speed = $('play-speed');
  slider.max = String(summary.rows - 1);
  slider.value = '0';
  let wanted = 0, loading = false, playing = false, last = 0;
  const show = async (row) => {
    wanted = row;
    if (loading) return;
    loading = true;
    try {
      while (true) {
        const target = wanted;
        const r = await fetch(withToken('/api/frame?row=' + target));
        const frame = await r.json();
        if (r.ok) { applyFrame(frame); $('play-time').textContent = frame.t.toFixed(2) + ' s'; }
        if (wanted === target) break;
      }
    } catch (e) { $('error').textContent = 'the viewer does not answer: ' + e; }
    loading = false;
  };
  slider.addEventListener('input', () => show(Number(slider.value)));
  const setPlaying = (on) => { playing = on; play.textContent = on ? 'pause' : 'play'; last = performance.now(); };
  play.addEventListener('click', () => setPlaying(!playing));
  window.addEventListener('keydown', (e) => { if (e.key === ' ') { e.preventDefault(); setPlaying(!playing); } });
  // Rows are one policy period apart: advance by the wall time passed times the speed.
  const tick = (now) => {
    requestAnimationFrame(tick);
    if (!playing) return;
    const rows = Math.floor((now - last) / 1000 * Number(speed.value) / summary.period_s);
    if (rows < 1) return;
    last += rows * summary.period_s / Number(speed.value) * 1000;
    const next = Math.min(summary.rows - 1, Number(slider.value) + rows);
    slider.value = String(next);
    show(next);
    if (next === summary.rows - 1) setPlaying(false);
  };
  requestAnimationFrame(tick);
  probe.view = summary;
  probe.showRow = (row) => { slider.value = String(row); return show(row); };
  show(0);
}
