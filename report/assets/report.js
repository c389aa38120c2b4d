// The run report page: builds the strip chart and the cross-plots from the
// inlined JSON (written by `arfds plot`) with dygraphs. When done it sets
// #status data-state to "ok" (or "error" with the messages), which the browser
// test reads back.
(function () {
  'use strict';
  var status = document.getElementById('status');
  var errors = [];
  function fail(msg) {
    errors.push(String(msg));
    status.dataset.state = 'error';
    status.textContent = 'error: ' + errors.join('; ');
  }
  window.addEventListener('error', function (e) { fail(e.message); });

  var COLORS = ['#1f4e9c', '#c0392b', '#2e8b57', '#8e44ad', '#d35400', '#16a085', '#7f8c8d'];
  // Event markers: apart from every run colour and from each other (images.cpp uses the same).
  var EV_COLORS = { phase: '#00a0b0', interface: '#d62728', rcs: '#ff9900' };
  var JET_NAMES = ['rolp', 'roln', 'pitp', 'pitn', 'yawp', 'yawn'];

  function el(tag, cls, text) {
    var e = document.createElement(tag);
    if (cls) e.className = cls;
    if (text !== undefined) e.textContent = text;
    return e;
  }
  function runColor(i) { return COLORS[i % COLORS.length]; }
  function unitOf(D, sig) {
    for (var i = 0; i < D.runs.length; i++) if (D.runs[i].cols[sig]) return D.runs[i].cols[sig].unit;
    return '';
  }
  function withUnit(label, unit) { return unit ? label + ' [' + unit + ']' : label; }

  // Rows [x, s1, s2, ...] where each series comes from its own (x, y) list:
  // a row per point, the other series null, so runs on different time grids
  // share one chart. sortX: time charts; otherwise rows keep flight order
  // (cross-plots), with a null row at each x extreme so zoom-out shows all.
  function mergeSeries(series, sortX) {
    var rows = [], n = series.length, lo = Infinity, hi = -Infinity;
    series.forEach(function (s, k) {
      for (var i = 0; i < s.x.length; i++) {
        var x = s.x[i], y = s.y[i];
        if (x === null || y === null) continue;
        var row = new Array(n + 1).fill(null);
        row[0] = x;
        row[k + 1] = y;
        rows.push(row);
        if (x < lo) lo = x;
        if (x > hi) hi = x;
      }
    });
    if (sortX) {
      rows.sort(function (a, b) { return a[0] - b[0]; });
    } else if (rows.length) {
      var first = new Array(n + 1).fill(null), last = new Array(n + 1).fill(null);
      first[0] = lo; last[0] = hi;
      rows.unshift(first);
      rows.push(last);
    }
    return rows;
  }

  // Event markers under every time chart: full-height lines for phase changes
  // and the interface, short ticks at the bottom for RCS jet changes.
  function eventUnderlay(D, labelPhases) {
    return function (ctx, area, g) {
      var nPhase = 0;  // alternate label heights so close phase changes stay readable
      D.runs.forEach(function (r, i) {
        r.events.forEach(function (e) {
          var c = EV_COLORS[e.cls];
          if (!c) return;
          var x = g.toDomXCoord(e.t);
          if (x < area.x || x > area.x + area.w) return;
          ctx.strokeStyle = c;
          ctx.lineWidth = e.cls === 'rcs' ? 1 : 1.5;
          ctx.setLineDash(i === 0 ? [] : [4, 3]);
          ctx.beginPath();
          if (e.cls === 'rcs') {
            ctx.moveTo(x, area.y + area.h);
            ctx.lineTo(x, area.y + area.h - 6 - 3 * i);
          } else {
            ctx.moveTo(x, area.y);
            ctx.lineTo(x, area.y + area.h);
          }
          ctx.stroke();
          if (labelPhases && e.cls === 'phase' && i === 0) {
            ctx.fillStyle = c;
            ctx.font = '10px sans-serif';
            ctx.fillText(e.text.replace('guidance ', ''), x + 3, area.y + 10 + 11 * (nPhase++ % 2));
          }
        });
      });
      ctx.setLineDash([]);
    };
  }

  var charts = 0, notRecorded = [];
  function notRecordedBox(div, what) {
    div.classList.add('not-recorded');
    div.dataset.state = 'not-recorded';
    div.textContent = what + ': not recorded';
  }
  function draw(div, rows, opts) {
    var g = new Dygraph(div, rows, opts);
    div.dataset.state = 'drawn';
    var pts = 0;
    for (var i = 0; i < rows.length; i++) for (var k = 1; k < rows[i].length; k++) if (rows[i][k] !== null) pts++;
    div.dataset.points = String(pts);
    charts++;
    return g;
  }

  function main() {
    var D = JSON.parse(document.getElementById('arfds-data').textContent);
    var runLabels = D.runs.map(function (r) { return r.label; });

    // Run table: colour, label, folder, scenario, how it stopped, notes.
    var tbody = document.querySelector('#runs tbody');
    D.runs.forEach(function (r, i) {
      var tr = el('tr');
      var sw = el('td'); var s = el('span', 'swatch'); s.style.background = runColor(i); sw.appendChild(s);
      tr.appendChild(sw);
      tr.appendChild(el('td', '', r.label));
      tr.appendChild(el('td', '', r.dir));
      tr.appendChild(el('td', '', r.scenario));
      var stop = r.events.filter(function (e) { return e.cls === 'interface'; }).pop();
      tr.appendChild(el('td', '', stop ? stop.text + ' at t = ' + stop.t.toFixed(2) + ' s' : ''));
      tr.appendChild(el('td', '', r.notes.join('; ')));
      tbody.appendChild(tr);
    });

    // Event table: every event of every run with its time.
    var evBody = document.querySelector('#events tbody');
    D.runs.forEach(function (r, i) {
      r.events.forEach(function (e) {
        var tr = el('tr', 'ev-' + e.cls);
        if (D.runs.length > 1) tr.appendChild(el('td', '', r.name));
        tr.appendChild(el('td', 'num', e.t.toFixed(2)));
        tr.appendChild(el('td', '', e.kind));
        tr.appendChild(el('td', '', e.text));
        evBody.appendChild(tr);
      });
    });
    if (D.runs.length <= 1) document.querySelector('#events .run-col').remove();

    // Peaks of the strip channels, from every sample recorded.
    var pkBody = document.querySelector('#peaks tbody');
    D.runs.forEach(function (r) {
      r.peaks.forEach(function (p) {
        var c = r.cols[p.sig];
        var tr = el('tr');
        tr.appendChild(el('td', '', (D.runs.length > 1 ? r.name + ': ' : '') + p.sig));
        tr.appendChild(el('td', '', c ? c.unit : ''));
        tr.appendChild(el('td', 'num', p.min.toPrecision(6)));
        tr.appendChild(el('td', 'num', p.t_min.toFixed(2)));
        tr.appendChild(el('td', 'num', p.max.toPrecision(6)));
        tr.appendChild(el('td', 'num', p.t_max.toFixed(2)));
        tr.appendChild(el('td', '', (c ? c.interval : '') + ', ' + p.samples + ' samples'));
        pkBody.appendChild(tr);
      });
    });

    var timeGraphs = [];
    var strip = document.getElementById('strip');
    D.layout.strip.forEach(function (ch, idx) {
      var row = el('div', 'row');
      var name = el('div', 'name', (idx + 1) + '. ' + withUnit(ch.label, unitOf(D, ch.sig)));
      name.appendChild(el('span', 'sig', ch.sig));
      var rec = D.runs.filter(function (r) { return r.cols[ch.sig]; })[0];
      if (rec) name.appendChild(el('span', 'interval', 'sampled ' + rec.cols[ch.sig].interval));
      row.appendChild(name);
      var div = el('div', 'chart');
      div.dataset.sig = ch.sig;
      div.id = 'strip-' + idx;
      row.appendChild(div);
      strip.appendChild(row);
      var absent = D.runs.filter(function (r) { return !r.cols[ch.sig]; });
      if (absent.length === D.runs.length) {
        notRecorded.push(ch.sig);
        notRecordedBox(div, ch.sig);
        return;
      }
      if (absent.length)
        name.appendChild(el('span', 'partial', 'not recorded in ' + absent.map(function (r) { return r.name; }).join(', ')));
      var series = D.runs.map(function (r) {
        var c = r.cols[ch.sig];
        return c ? { x: c.t || r.t, y: c.v } : { x: [], y: [] };
      });
      timeGraphs.push(draw(div, mergeSeries(series, true), {
        labels: ['t'].concat(runLabels), colors: D.runs.map(function (r, i) { return runColor(i); }),
        connectSeparatedPoints: true, xlabel: idx === D.layout.strip.length - 1 ? 'time [s]' : undefined,
        axisLabelWidth: 60, underlayCallback: eventUnderlay(D, idx === 0), legend: 'onmouseover',
        axes: { y: { pixelsPerLabel: 18 } },
        labelsSeparateLines: true, animatedZooms: false
      }));
    });

    var panels = document.getElementById('panels');
    D.layout.panels.forEach(function (p) {
      var box = el('div', 'panel');
      box.appendChild(el('h3', '', p.title));
      var div = el('div', 'chart');
      div.id = 'panel-' + p.id;
      div.dataset.sig = p.ys.join(' ');
      box.appendChild(div);
      panels.appendChild(box);
      var timeX = p.x === 't';
      var series = [], labels = [];
      var jets = p.id === 'jets';
      D.runs.forEach(function (r, i) {
        p.ys.forEach(function (y) {
          var short = y.replace(/^.*\./, '');
          var lab = (D.runs.length > 1 ? r.name + ': ' : '') + (p.ys.length > 1 ? short : withUnit(p.y_label, unitOf(D, y)));
          if (jets && r.jets[y]) {
            // Exact on/off steps from the event log, from 0 jets at t0 to the run's end.
            var x = [r.t[0]], v = [0];
            r.jets[y].forEach(function (e) { x.push(e[0]); v.push(e[1]); });
            x.push(r.t[r.t.length - 1]); v.push(v[v.length - 1]);
            series.push({ x: x, y: v, run: i });
          } else if (r.cols[y] && timeX) {
            series.push({ x: r.cols[y].t || r.t, y: r.cols[y].v, run: i });
          } else if (r.xy.cols[y] && r.xy.cols[p.x]) {  // both every step: the same rows
            series.push({ x: r.xy.cols[p.x], y: r.xy.cols[y], run: i });
          } else if (r.cols[y] && r.cols[p.x] && !r.cols[y].every_step && !r.cols[p.x].every_step) {
            series.push({ x: r.cols[p.x].v, y: r.cols[y].v, run: i });
          } else {
            return;
          }
          labels.push(lab + (jets && r.jets[y] ? ' (events)' : ''));
        });
      });
      var hasData = series.length > 0;
      if (p.point) {
        series.push({ x: [p.point.x], y: [p.point.y], run: -1 });
        labels.push(p.point.label || 'point');
      }
      if (!hasData) {
        notRecorded.push(p.id);
        notRecordedBox(div, p.ys.concat(timeX ? [] : [p.x]).join(', '));
        return;
      }
      var colors = series.map(function (s, k) {
        if (s.run < 0) return '#000';
        return p.ys.length > 1 ? COLORS[(k % p.ys.length + s.run * p.ys.length) % COLORS.length] : runColor(s.run);
      });
      var opts = {
        labels: [p.x].concat(labels), colors: colors, connectSeparatedPoints: true,
        xlabel: withUnit(p.x_label, timeX ? 's' : unitOf(D, p.x)),
        ylabel: withUnit(p.y_label, unitOf(D, p.ys[0])), legend: 'always', labelsSeparateLines: true,
        axisLabelWidth: 60, animatedZooms: false, series: {}
      };
      if (jets) opts.stepPlot = true;
      if (timeX) opts.underlayCallback = eventUnderlay(D, false);
      if (p.point) opts.series[p.point.label || 'point'] = { strokeWidth: 0, drawPoints: true, pointSize: 5 };
      series.forEach(function (s, k) {
        if (s.run > 0) opts.series[labels[k]] = Object.assign(opts.series[labels[k]] || {}, { strokePattern: [6, 3] });
      });
      var g = draw(div, mergeSeries(series, timeX), opts);
      if (timeX) timeGraphs.push(g);
    });

    if (timeGraphs.length > 1) Dygraph.synchronize(timeGraphs, { zoom: true, selection: true, range: false });
    status.dataset.charts = String(charts);
    status.dataset.notRecorded = notRecorded.join(' ');
    // report.html?only=cross (or strip): that part alone, for screenshots.
    var only = /[?&]only=(\w+)/.exec(location.search);
    if (only) document.body.classList.add('only-' + only[1]);
    if (!errors.length) {
      status.dataset.state = 'ok';
      status.textContent = charts + ' charts' + (notRecorded.length ? '; not recorded: ' + notRecorded.join(', ') : '');
    }
  }

  try {
    main();
  } catch (e) {
    fail(e && e.stack ? e.stack : e);
  }
})();
