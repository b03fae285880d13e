// stats_panel.mjs — the comparison table. Each side's entry is { triangles, vertices, timeMs,
// reportedError, measure, heat } (any may be missing) or { unavailable: reason }. Geometric errors are
// shown relative to the original's bounding-box diagonal, as a percentage, because absolute units depend
// on the model.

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

// Rows: [label, (side) => text]. A side that is unavailable fills its column with the reason.
function rows(layout) {
  const list = [
    ['triangles', (s) => (s.triangles !== undefined ? s.triangles.toLocaleString('en-US') : '—')],
    ['vertices', (s) => (s.vertices !== undefined ? s.vertices.toLocaleString('en-US') : '—')],
    ['time (worker, ms)', (s) => (Number.isFinite(s.timeMs) ? s.timeMs.toFixed(0) : '—')],
    ['own error estimate', (s) => number(s.reportedError)],
    ['geometric RMS (our measure)', (s) => (s.measure ? percent(s.measure.geometricRms, s.measure.diagonal) : s.measureNote || '—')],
    ['Hausdorff (our measure)', (s) => (s.measure ? percent(s.measure.hausdorff, s.measure.diagonal) : s.measureNote || '—')],
  ];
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
  for (const [label, format] of rows(layout)) {
    const row = document.createElement('tr');
    const name = document.createElement('td');
    name.textContent = label;
    row.append(name);
    for (const side of [stats.lodkit, stats.meshopt]) {
      const cell = document.createElement('td');
      if (!side) {
        cell.textContent = '…';
      } else if (side.unavailable) {
        cell.textContent = label === 'triangles' ? side.unavailable : '';
        cell.className = 'unavailable';
      } else {
        cell.textContent = format(side);
      }
      row.append(cell);
    }
    tbody.append(row);
  }
}
