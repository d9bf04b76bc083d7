// nbvscout navigation monitor: draws the state document (offboard/monitor/
// state_json.hpp) as SVG, 1 unit = 1 m, world y up (the #world group is
// scale(1,-1)), and sends the user's requests (MonitorServer's /api/*).
'use strict';

(function () {
  const SVG = 'http://www.w3.org/2000/svg';
  const map = document.getElementById('map');
  const world = document.getElementById('world');
  const answerBox = document.getElementById('answer');
  let latest = null;

  function el(name, attrs, cls) {
    const e = document.createElementNS(SVG, name);
    for (const k in attrs) e.setAttribute(k, attrs[k]);
    if (cls) e.setAttribute('class', cls);
    return e;
  }
  function pts(list) { return list.map(p => p[0] + ',' + p[1]).join(' '); }
  function clear(id) { const g = document.getElementById(id); while (g.firstChild) g.removeChild(g.firstChild); return g; }
  function text(id, s) { document.getElementById(id).textContent = s; }

  // The edges of one ring as maximal runs of one label: [{label, points}].
  function runs(ring) {
    const n = ring.points.length, labels = ring.labels;
    if (n < 2 || labels.length !== n) return [];
    let start = 0;
    while (start < n && labels[start] === labels[(start + n - 1) % n]) start++;
    if (start === n) return [{label: labels[0], points: ring.points.concat([ring.points[0]])}];
    const out = [];
    let cur = null;
    for (let k = 0; k < n; k++) {
      const i = (start + k) % n;
      if (!cur || labels[i] !== cur.label) {
        cur = {label: labels[i], points: [ring.points[i]]};
        out.push(cur);
      }
      cur.points.push(ring.points[(i + 1) % n]);
    }
    return out;
  }

  function fitView(b) {
    if (!b) b = [-5, -5, 5, 5];
    const m = 1.0;
    const x0 = b[0] - m, y0 = b[1] - m, w = Math.max(b[2] - b[0] + 2 * m, 2), h = Math.max(b[3] - b[1] + 2 * m, 2);
    map.setAttribute('viewBox', x0 + ' ' + (-(y0 + h)) + ' ' + w + ' ' + h);
  }

  function drawRegion(s) {
    const g = clear('region');
    if (s.region.length > 0) {
      const d = s.region.map(r => 'M' + pts(r.points).replace(/ /g, ' L') + ' Z').join(' ');
      g.appendChild(el('path', {d: d}, 'region-fill'));
    }
    for (const ring of s.region) {
      for (const run of runs(ring)) {
        g.appendChild(el('polyline', {points: pts(run.points)}, 'edge ' + (run.label === 'S' ? 'solid' : 'free')));
      }
    }
    // Free edges the planner closed as unobservable, drawn over the free ones, the reason as a tooltip.
    for (const c of (s.free_edges.closed || [])) {
      const line = el('line', {x1: c.a[0], y1: c.a[1], x2: c.b[0], y2: c.b[1]}, 'edge closed');
      line.dataset.reason = c.reason;
      const title = el('title', {});
      title.textContent = 'closed: ' + c.reason;
      line.appendChild(title);
      g.appendChild(line);
    }
  }

  function drawObjects(s) {
    const g = clear('objects');
    for (const o of s.small_objects) g.appendChild(el('circle', {cx: o.x, cy: o.y, r: Math.max(o.radius_m, 0.05)}, 'small-object'));
    for (const t of s.transients) g.appendChild(el('polyline', {points: pts(t)}, 'transient'));
    const sc = clear('scan');
    for (const line of s.scan) sc.appendChild(el('polyline', {points: pts(line)}, 'scan'));
  }

  // The pose graph's loop closures: a line between the two views' sensing positions.
  function drawGraph(s) {
    const g = clear('loops');
    const graph = s.graph || {loops: [], optimisations: 0, max_shift_m: 0};
    for (const l of graph.loops) g.appendChild(el('line', {x1: l[0], y1: l[1], x2: l[2], y2: l[3]}, 'loop-closure'));
    text('graph', graph.loops.length + ' loop closures, ' + graph.optimisations + ' optimisations' +
      (graph.optimisations > 0 ? ' (last moved a view ' + (100 * graph.max_shift_m).toFixed(1) + ' cm)' : ''));
  }

  function drawRobot(s) {
    const trail = clear('trail');
    if (s.trail.length > 1) trail.appendChild(el('polyline', {points: pts(s.trail)}));
    const sensing = clear('sensing');
    for (const p of s.sensing) sensing.appendChild(el('circle', {cx: p[0], cy: p[1], r: 0.1}, 'sensing'));
    const cands = clear('candidates');
    let best = 0;
    for (const c of s.candidates) best = Math.max(best, c[3]);
    for (const c of s.candidates) {
      const t = best > 0 ? Math.max(0, Math.min(1, c[3] / best)) : 0;
      const circle = el('circle', {cx: c[0], cy: c[1], r: 0.08, fill: 'hsl(' + Math.round(240 * (1 - t)) + ',90%,45%)'}, 'candidate');
      const title = el('title', {});
      title.textContent = 'gain ' + c[2].toFixed(2) + ' m², goodness ' + c[3].toFixed(3);
      circle.appendChild(title);
      cands.appendChild(circle);
    }
    document.getElementById('planned-path').setAttribute('points', pts(s.path));
    const goal = document.getElementById('goal');
    if (s.goal) {
      goal.setAttribute('cx', s.goal.x);
      goal.setAttribute('cy', s.goal.y);
      goal.setAttribute('visibility', 'visible');
    } else {
      goal.setAttribute('visibility', 'hidden');
    }
    const robot = document.getElementById('robot');
    robot.setAttribute('transform', 'translate(' + s.robot.x + ',' + s.robot.y + ') rotate(' + (s.robot.theta * 180 / Math.PI) + ')');
    robot.dataset.x = s.robot.x;
    robot.dataset.y = s.robot.y;
    robot.dataset.theta = s.robot.theta;
  }

  function drawStatus(s) {
    text('phase', s.phase + (s.paused && s.phase !== 'paused' ? ' (paused)' : ''));
    text('views', String(s.views));
    text('path-m', s.path_m.toFixed(2) + ' m');
    const closed = (s.free_edges.closed || []).length;
    text('free-edges', s.free_edges.count + (s.free_edges.count > 0 ? ' (longest ' + s.free_edges.longest_m.toFixed(2) + ' m' +
      (closed > 0 ? ', ' + closed + ' closed: unobservable' : '') + ')' : ''));
    const link = document.getElementById('robot-link');
    link.textContent = s.robot_connected ? 'connected' : 'not connected';
    link.className = s.robot_connected ? '' : 'down';
    const stop = document.getElementById('protective-stop');
    const ps = s.protective_stop || {active: false, count: 0};
    stop.textContent = (ps.active ? 'ENGAGED' : 'clear') + (ps.count > 0 ? ' (' + ps.count + ' so far)' : '');
    stop.className = ps.active ? 'down' : '';
    text('message', s.message);
    document.getElementById('btn-pause').textContent = s.paused ? 'Resume' : 'Pause';
    document.getElementById('btn-continuous').textContent = s.continuous ? 'Continuous off' : 'Continuous on';
  }

  function render(s) {
    latest = s;
    fitView(s.bounds);
    drawRegion(s);
    drawObjects(s);
    drawGraph(s);
    drawRobot(s);
    drawStatus(s);
    document.body.dataset.seq = s.seq;
  }

  function setConnection(up, why) {
    const c = document.getElementById('connection');
    c.textContent = why;
    c.className = up ? '' : 'down';
  }

  function showAnswer(accepted, message) {
    answerBox.textContent = message;
    answerBox.className = accepted === null ? 'pending' : (accepted ? 'accepted' : 'refused');
  }

  // A request waits WAIT_S at most: the server is told (Prefer: wait), so it
  // drops the request rather than act on it after that; the page gives up
  // 2 s later (network margin) and says so.
  const WAIT_S = 10;
  function post(path, body) {
    const abort = new AbortController();
    const timer = setTimeout(() => abort.abort(), (WAIT_S + 2) * 1000);
    const init = {method: 'POST', headers: {'Content-Type': 'application/json', 'Prefer': 'wait=' + WAIT_S},
                  body: body ? JSON.stringify(body) : '{}', signal: abort.signal};
    return fetch(path, init)
      .then(r => r.json().then(j => showAnswer(r.status === 200 && j.accepted, j.message || ('HTTP ' + r.status))))
      .catch(e => showAnswer(false, e.name === 'AbortError' ? 'no answer from the monitor in ' + (WAIT_S + 2) + ' s'
                                                           : 'no connection to the monitor (' + e.message + ')'))
      .finally(() => clearTimeout(timer));
  }

  document.getElementById('btn-next').addEventListener('click', () => post('api/next'));
  document.getElementById('btn-pause').addEventListener('click', () => post(latest && latest.paused ? 'api/resume' : 'api/pause'));
  document.getElementById('btn-continuous').addEventListener('click', () => post('api/continuous', {on: !(latest && latest.continuous)}));

  // A click on the map: the screen point back through the #world group's
  // matrix (viewBox fit and y flip) gives world coordinates.
  map.addEventListener('click', ev => {
    const m = world.getScreenCTM();
    if (!m) return;
    const p = new DOMPoint(ev.clientX, ev.clientY).matrixTransform(m.inverse());
    const x = Math.round(p.x * 1000) / 1000, y = Math.round(p.y * 1000) / 1000;
    showAnswer(null, 'asking to go to (' + x.toFixed(2) + ', ' + y.toFixed(2) + ') ...');
    post('api/goal', {x: x, y: y});
  });

  function connect() {
    const es = new EventSource('events');
    es.addEventListener('open', () => setConnection(true, 'connected'));
    es.addEventListener('state', ev => {
      try { render(JSON.parse(ev.data)); } catch (e) { setConnection(false, 'bad state: ' + e.message); }
    });
    es.addEventListener('error', () => {
      if (es.readyState === EventSource.CLOSED) {
        // Refused (401/403: this page's session is not the running monitor's,
        // e.g. after a restart with a new token; 503: too many pages open)?
        fetch('api/state', {cache: 'no-store'})
          .then(r => r.status === 401 || r.status === 403
            ? r.json().then(j => setConnection(false, j.message + ' (retrying)'))
            : setConnection(false, r.status === 503 ? 'too many monitor pages open, retrying' : 'disconnected, retrying'))
          .catch(() => setConnection(false, 'disconnected, retrying'));
        setTimeout(connect, 2000);
      } else {
        setConnection(false, 'reconnecting');
      }
    });
  }
  connect();
})();
