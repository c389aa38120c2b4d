// The dispersion study report page: summary table, failures, histograms,
// scatter plots and the correlation table from the inlined JSON (written by
// `arfds montecarlo`, report/src/study_report.cpp) with dygraphs. When done
// it sets #status data-state to "ok" with data-charts (or "error" with the
// messages), which the browser test reads back.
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

  var OK_COLOR = '#1f4e9c', FAIL_COLOR = '#d62728';
  var MAX_FAILED_ROWS = 200;

  function el(tag, cls, text) {
    var e = document.createElement(tag);
    if (cls) e.className = cls;
    if (text !== undefined) e.textContent = text;
    return e;
  }
  function fmt(v) {
    if (v === null || v === undefined) return '';
    if (v === 0) return '0';
    var a = Math.abs(v);
    if (a >= 1e-3 && a < 1e7) return String(Number(v.toPrecision(6)));
    return v.toExponential(4);
  }
  function cell(tr, text, cls) { var td = el('td', cls, text); tr.appendChild(td); return td; }
  function link(href, text) { var a = el('a', '', text); a.href = href; return a; }
  var UNITS = {};
  // A column's unit from study.columns ('' for none) and its "name [unit]" label.
  function unit(n) { var u = UNITS[n] || ''; return u === '-' ? '' : u; }  // '-': the model's "no unit"
  function label(n) { return unit(n) ? n + ' [' + unit(n) + ']' : n; }
  function withUnit(v, n) { return fmt(v) + (unit(n) ? ' ' + unit(n) : ''); }

  var charts = 0;

  function main() {
    var D = JSON.parse(document.getElementById('arfds-data').textContent);
    var nrows = D.run.length, nfail = D.failed.length;
    UNITS = D.units || {};
    var constants = D.constants || {};
    var histHref = {};
    D.history.forEach(function (h) { if (!histHref[h.run]) histHref[h.run] = h.href; });

    // The study: scenario, seed, runs.
    var sb = document.querySelector('#study tbody');
    [['scenario', D.study.scenario], ['seed', String(D.study.seed)],
     ['runs', nrows + (nrows === D.study.runs_total ? '' : ' of ' + D.study.runs_total + ' (incomplete)')],
     ['inputs', D.inputs.length + ' dispersed'], ['outcome metrics', String(D.metrics.length)],
     ['failed runs', String(nfail) + (nrows ? ' (' + (100 * nfail / nrows).toFixed(1) + ' %)' : '')]
    ].forEach(function (p) {
      var tr = el('tr'); tr.appendChild(el('th', '', p[0])); cell(tr, p[1]); sb.appendChild(tr);
    });

    // Summary statistics: metrics over the successful runs, then inputs over all.
    var t = el('table', 'grid'); t.id = 'summary-table';
    var head = el('tr');
    ['column', 'unit', 'over', 'n', 'mean', 'sd', 'min', 'p01', 'p05', 'p50', 'p95', 'p99', 'max'].forEach(function (h) {
      head.appendChild(el('th', '', h));
    });
    t.appendChild(head);
    function section(title, names) {
      var tr = el('tr', 'sep'); var td = cell(tr, title); td.colSpan = 13; t.appendChild(tr);
      names.forEach(function (n) {
        var s = D.stats[n], r = el('tr');
        r.dataset.col = n;
        cell(r, n); cell(r, UNITS[n] || '', 'unit'); cell(r, s.over === 'ok' ? 'successful runs' : 'all runs'); cell(r, String(s.n), 'num');
        ['mean', 'sd', 'min', 'p01', 'p05', 'p50', 'p95', 'p99', 'max'].forEach(function (k) { cell(r, fmt(s[k]), 'num'); });
        t.appendChild(r);
      });
    }
    section('outcome metrics', D.metrics);
    section('dispersed inputs', D.inputs);
    document.getElementById('summary').appendChild(t);

    // Failures: count by reason, then the failed runs.
    var fs = document.getElementById('failures');
    fs.appendChild(el('p', '', nfail + ' of ' + nrows + ' runs failed' + (nfail ? ':' : '.')));
    if (nfail) {
      var rt = el('table', 'grid'); rt.id = 'failure-reasons';
      var rh = el('tr'); rh.appendChild(el('th', '', 'reason')); rh.appendChild(el('th', '', 'runs')); rt.appendChild(rh);
      D.failure_reasons.forEach(function (p) { var tr = el('tr'); cell(tr, p[0]); cell(tr, String(p[1]), 'num'); rt.appendChild(tr); });
      fs.appendChild(rt);
      var ft = el('table', 'grid'); ft.id = 'failed-runs';
      var fh = el('tr'); ['run', 'reason', 'time history'].forEach(function (h) { fh.appendChild(el('th', '', h)); }); ft.appendChild(fh);
      D.failed.slice(0, MAX_FAILED_ROWS).forEach(function (f) {
        var tr = el('tr', 'fail'); cell(tr, String(f.run), 'num'); cell(tr, f.reason);
        var td = cell(tr, ''); if (histHref[f.run]) td.appendChild(link(histHref[f.run], 'report'));
        ft.appendChild(tr);
      });
      fs.appendChild(ft);
      if (nfail > MAX_FAILED_ROWS)
        fs.appendChild(el('p', 'help', '... and ' + (nfail - MAX_FAILED_ROWS) + ' more failed runs in runs.csv.'));
    }

    // The runs whose time histories were kept (--keep-history): their own reports.
    var hs = document.getElementById('history');
    if (!D.history.length) {
      hs.appendChild(el('p', 'none', 'No time histories kept (arfds montecarlo ... --keep-history K,... keeps run K\'s).'));
    } else {
      var okOf = {};
      D.run.forEach(function (k, i) { okOf[k] = D.ok[i]; });
      var ht = el('table', 'grid'); ht.id = 'history-table';
      var hh = el('tr'); ['run', 'outcome', 'report'].forEach(function (h) { hh.appendChild(el('th', '', h)); }); ht.appendChild(hh);
      D.history.forEach(function (h) {
        var tr = el('tr', okOf[h.run] === 0 ? 'fail' : ''); cell(tr, String(h.run), 'num');
        cell(tr, okOf[h.run] === undefined ? 'not in runs.csv' : okOf[h.run] ? 'ok' : 'failed');
        cell(tr, '').appendChild(link(h.href, h.label + ' report'));
        ht.appendChild(tr);
      });
      hs.appendChild(ht);
    }

    // Histograms: the bins of histograms.csv, drawn as steps.
    // Metrics with no scatter plot: r undefined against every input (constant, or < 3 successful runs).
    var noScatter = D.metrics.filter(function (m) { return !D.scatter.plots.some(function (p) { return p.y === m; }); });
    var hists = document.getElementById('hists');
    D.metrics.forEach(function (m, i) {
      var h = D.histograms[m], box = el('div', 'hist');
      box.appendChild(el('h3', '', label(m)));
      var div = el('div', 'chart'); div.id = 'hist-' + i; div.dataset.metric = m; div.dataset.unit = unit(m);
      box.appendChild(div); hists.appendChild(box);
      var total = h.count.reduce(function (a, b) { return a + b; }, 0);
      div.dataset.count = String(total);
      div.dataset.bins = String(h.count.length);
      if (!h.count.length) { div.className += ' not-recorded'; div.dataset.state = 'empty'; div.textContent = 'no successful run'; return; }
      if (constants[m]) {  // one value in every successful run: stated, not drawn as a bar
        div.className = 'constant'; div.dataset.state = 'constant'; div.textContent = m + ' ' + constants[m].text;
        return;
      }
      var rows = [];
      var hi = h.edges[h.edges.length - 1];
      for (var b = 0; b < h.count.length; b++) rows.push([h.edges[b], h.count[b]]);
      rows.push([hi, h.count[h.count.length - 1]]);
      new Dygraph(div, rows, {
        labels: [label(m), 'runs'], colors: [OK_COLOR], stepPlot: true, fillGraph: true, fillAlpha: 0.4,
        includeZero: true, xlabel: label(m), ylabel: 'runs', axisLabelWidth: 55, legend: 'onmouseover', animatedZooms: false
      });
      div.dataset.state = 'drawn';
      charts++;
    });

    // Scatter plots: each metric against its most correlated inputs; failed runs red.
    var picked = {};
    D.scatter.plots.forEach(function (p) { picked[p.y + '\u0000' + p.x] = true; });
    document.getElementById('note-scatter').textContent = D.scatter.all
      ? 'Each outcome metric against every dispersed input.'
      : 'Each outcome metric against its ' + D.scatter.per_metric + ' most correlated inputs (largest |r|, of ' +
        D.inputs.length + '); the correlation table below has them all.';
    if (noScatter.length)
      document.getElementById('note-scatter').textContent += ' No scatter plot for ' + noScatter.join(', ') +
        ': r is undefined against every input (the metric is constant over the successful runs, or fewer than 3 of them).';
    var sc = document.getElementById('scatters');
    var info = el('div'); info.id = 'picked'; sc.appendChild(info);
    var rowsOf = {};
    D.scatter.plots.forEach(function (p, k) {
      if (!rowsOf[p.y]) {
        rowsOf[p.y] = el('div', 'metric-row');
        rowsOf[p.y].appendChild(el('h3', 'metric', label(p.y)));
        sc.appendChild(rowsOf[p.y]);
      }
      var box = el('div', 'scatter');
      box.appendChild(el('h3', '', label(p.x) + (p.r === null ? ' (r undefined)' : ' (r = ' + p.r.toFixed(3) + ')')));
      var div = el('div', 'chart'); div.id = 'scatter-' + k; div.dataset.x = p.x; div.dataset.y = p.y;
      box.appendChild(div); rowsOf[p.y].appendChild(box);
      var xs = D.cols[p.x], ys = D.cols[p.y], pts = [], nok = 0, nf = 0, noValue = [];
      for (var i = 0; i < nrows; i++) {
        if (xs[i] !== null && ys[i] === null && !D.ok[i]) noValue.push(xs[i]);  // failed before the metric
        if (xs[i] === null || ys[i] === null) continue;
        pts.push({ x: xs[i], y: ys[i], ok: D.ok[i], run: D.run[i] });
        if (D.ok[i]) nok++; else nf++;
      }
      pts.sort(function (a, b) { return a.x - b.x || a.run - b.run; });
      div.dataset.points = String(nok);
      div.dataset.failedPoints = String(nf);
      div.dataset.failedTicks = String(noValue.length);
      if (noValue.length)
        box.appendChild(el('div', 'help', noValue.length + ' failed run' + (noValue.length > 1 ? 's' : '') +
                                          ' without a value: red ticks on the x axis'));
      if (!pts.length) { div.className += ' not-recorded'; div.dataset.state = 'empty'; div.textContent = 'no values'; return; }
      var rows = pts.map(function (q) { return [q.x, q.ok ? q.y : null, q.ok ? null : q.y]; });
      new Dygraph(div, rows, {
        labels: [label(p.x), 'ok', 'failed'], colors: [OK_COLOR, FAIL_COLOR], strokeWidth: 0, drawPoints: true,
        pointSize: 2, highlightCircleSize: 4, xlabel: label(p.x), ylabel: label(p.y), axisLabelWidth: 60, legend: 'onmouseover',
        animatedZooms: false, series: { failed: { pointSize: 3.5 } }, xRangePad: 6, yRangePad: 6,
        // Failed runs that have no value of the metric: red ticks at their input on the x axis.
        underlayCallback: function (ctx, area, g) {
          if (!noValue.length) return;
          ctx.strokeStyle = FAIL_COLOR;
          ctx.lineWidth = 1.5;
          ctx.beginPath();
          noValue.forEach(function (x) {
            var X = g.toDomXCoord(x);
            if (X < area.x || X > area.x + area.w) return;
            ctx.moveTo(X, area.y + area.h);
            ctx.lineTo(X, area.y + area.h - 8);
          });
          ctx.stroke();
        },
        pointClickCallback: function (e, pt) {
          var q = null;  // the run drawn at that point (dygraphs gives the values)
          for (var j = 0; j < pts.length && !q; j++)
            if (pts[j].x === pt.xval && pts[j].y === pt.yval && (pts[j].ok ? 'ok' : 'failed') === pt.name) q = pts[j];
          if (!q) return;
          info.textContent = 'run ' + q.run + (q.ok ? '' : ' (failed)') + ': ' + p.x + ' = ' + withUnit(q.x, p.x) + ', ' +
                             p.y + ' = ' + withUnit(q.y, p.y);
          if (histHref[q.run]) { info.appendChild(document.createTextNode(' ')); info.appendChild(link(histHref[q.run], 'its report')); }
        }
      });
      div.dataset.state = 'drawn';
      charts++;
    });

    // Correlation table: inputs down, metrics across.
    var ct = el('table', 'grid corr'); ct.id = 'corr-table';
    var ch = el('tr'); ch.appendChild(el('th', '', 'input \\ metric'));
    D.metrics.forEach(function (m) { ch.appendChild(el('th', 'rot', label(m))); });
    ct.appendChild(ch);
    D.inputs.forEach(function (x, i) {
      var tr = el('tr'); tr.appendChild(el('th', '', label(x)));
      D.metrics.forEach(function (m) {
        var r = D.corr[m][i];
        var td = cell(tr, r === null ? '' : r.toFixed(2), 'num');
        if (r !== null) td.style.background = r >= 0 ? 'rgba(31,78,156,' + Math.abs(r) * 0.6 + ')' : 'rgba(214,39,40,' + Math.abs(r) * 0.6 + ')';
        if (picked[m + '\u0000' + x]) td.className += ' picked';
      });
      ct.appendChild(tr);
    });
    document.getElementById('corr').appendChild(ct);

    status.dataset.charts = String(charts);
    status.dataset.constants = String(Object.keys(constants).length);
    status.dataset.failed = String(nfail);
    if (!errors.length) {
      status.dataset.state = 'ok';
      status.textContent = charts + ' charts; ' + nrows + ' runs, ' + nfail + ' failed';
    }
  }

  try {
    main();
  } catch (e) {
    fail(e && e.stack ? e.stack : e);
  }
})();
