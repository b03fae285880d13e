// stats_panel.mjs — the comparison table. Each side's entry is { triangles, missedTarget, vertices,
// timeMs, reportedError, measure, heat } (any may be missing) or { unavailable: reason }; stats.equalCount,
// when the sides reached different counts, is { triangles, pending } until the plot has run, then
// { triangles, lodkit, meshopt } with each side's plot.mjs errorAt (or null). Geometric errors are shown
// relative to the original's bounding-box diagonal, as a percentage, because absolute units depend on the
// model.

function percent(value, diagonal) {
  if (!Number.isFinite(value) || !(diagonal > 0)) return '—';
  return `${((100 * value) / diagonal).toPrecision(3)} %`;
}

function number(value, digits = 4) {
  return Number.isFinite(value) ? value.toPrecision(digits) : '—';
}

function attributeRow(measure, kind) {
  const entry = measure && measure.attributes ? measure.attributes.find((a) => a.kind === kind) : null;
  if (!entry) return '—';
  const angle = Number.isFinite(entry.meanAngleDeg) ? ` · ${entry.meanAngleDeg.toFixed(2)}° mean` : '';
  return `${number(entry.rms)} rms / ${number(entry.max)} max${angle}`;
}

function triangleCount(side, target) {
  if (side.triangles === undefined) return '—';
  const count = side.triangles.toLocaleString('en-US');
  return side.missedTarget ? `${count} · missed (+${Math.round((100 * (side.triangles - target)) / target)} %)` : count;
}

// The error of one side at the equal count: measured (a run reached it) or read between two plot points.
function equalCountError(entry, name) {
  if (entry.pending) return '… after the plot';
  const at = entry[name];
  if (!at) return '— not on the curve';
  const how = at.between ? 'interpolated' : at.measuredAt === entry.triangles ? 'measured' : `measured at ${at.measuredAt.toLocaleString('en-US')}`;
  return `${(100 * at.error).toPrecision(3)} % (${how})`;
}

// Rows: [label, (side, name) => text]. A side that is unavailable fills its column with the reason.
function rows(layout, stats) {
  const list = [
    [`triangles (target ${stats.targetTriangles.toLocaleString('en-US')})`, (s) => triangleCount(s, stats.targetTriangles)],
    ['vertices', (s) => (s.vertices !== undefined ? s.vertices.toLocaleString('en-US') : '—')],
    ['time (worker, ms)', (s) => (Number.isFinite(s.timeMs) ? s.timeMs.toFixed(0) : '—')],
    ['own error estimate', (s) => number(s.reportedError)],
    ['geometric RMS (our measure)', (s) => (s.measure ? percent(s.measure.geometricRms, s.measure.diagonal) : s.measureNote || '—')],
    ['Hausdorff (our measure)', (s) => (s.measure ? percent(s.measure.hausdorff, s.measure.diagonal) : s.measureNote || '—')],
  ];
  if (stats.equalCount) {
    const { triangles } = stats.equalCount;
    list.push([`geometric RMS at ${triangles.toLocaleString('en-US')} triangles (error curve)`, (s, name) => equalCountError(stats.equalCount, name)]);
  }
  for (const group of layout) {
    list.push([`${group.kind} error (our measure)`, (s) => attributeRow(s.measure, group.kind)]);
  }
  list.push(['heat map max (vertex distance)', (s) => (s.heat ? percent(s.heat.max, s.heat.diagonal) : '—')]);
  list.push(['heat map RMS (vertex distance)', (s) => (s.heat ? percent(s.heat.rms, s.heat.diagonal) : '—')]);
  return list;
}

// Fills tbody with one row per statistic for stats.lodkit and stats.meshopt, plus the original's size.
export function renderStats(tbody, stats, layout) {
  tbody.replaceChildren();
  const header = document.createElement('tr');
  header.innerHTML = '<td>original → target</td>';
  const span = document.createElement('td');
  span.colSpan = 2;
  span.textContent = `${stats.originalTriangles.toLocaleString('en-US')} → ${stats.targetTriangles.toLocaleString('en-US')} triangles`;
  header.append(span);
  tbody.append(header);
  for (const [label, format] of rows(layout, stats)) {
    const row = document.createElement('tr');
    const name = document.createElement('td');
    name.textContent = label;
    row.append(name);
    for (const key of ['lodkit', 'meshopt']) {
      const side = stats[key];
      const cell = document.createElement('td');
      if (!side) {
        cell.textContent = '…';
      } else if (side.unavailable) {
        cell.textContent = label.startsWith('triangles') ? side.unavailable : '';
        cell.className = 'unavailable';
      } else {
        cell.textContent = format(side, key);
        if (side.missedTarget && label.startsWith('triangles')) {
          cell.className = 'missed';
          cell.title = 'stopped more than 5 % above the target: compare the errors at equal triangle counts (below, after the plot)';
        }
      }
      row.append(cell);
    }
    tbody.append(row);
  }
}
