// stats_panel.mjs — the comparison table. Each side's entry is { triangles, missedTarget, vertices,
// timeMs, reportedErrorAbsolute, measure, heat, stopNote } (any may be missing) or { unavailable: reason };
// stats.equalCount,
// when the sides reached different counts, is { triangles, pending } until the plot has run, then
// { triangles, lodkit, meshopt } with each side's plot.mjs errorAt (or null). Geometric errors are shown
// relative to the original's bounding-box diagonal, as a percentage, because absolute units depend on the
// model; every row's label says its unit.

function percent(value, diagonal) {
  if (!Number.isFinite(value) || !(diagonal > 0)) return '—';
  return `${((100 * value) / diagonal).toPrecision(3)} %`;
}

function number(value, digits = 4) {
  return Number.isFinite(value) ? value.toPrecision(digits) : '—';
}

// Per attribute kind: the row's label and what its label cell's title explains. Normals (and tangents)
// are shown as angles: the Euclidean difference of unit vectors tops out at 2.000 wherever one sample's
// closest point faces the other way, which says nothing of the rest.
const ATTRIBUTE_ROWS = {
  normal: ['normal angle (our measure, degrees)', 'Angle between the normal at each sample and the normal at its closest point on the other mesh, both directions. The max is a single sample: 180° means some closest point lies on a surface facing the other way (thin walls, back-to-back faces), however rare; the mean says how far the normals turn overall.'],
  tangent: ['tangent angle (our measure, degrees)', 'As for normals, on the tangents\' xyz.'],
  texcoord: ['texcoord error (our measure, UV units)', 'Distance in UV space between the texture coordinates at each sample and at its closest point on the other mesh.'],
  color: ['color error (our measure, 0–1 per channel)', 'Euclidean distance between the colours (channels 0–1) at each sample and at its closest point on the other mesh.'],
};

// measure.attributes is in layout order: entry g is group g's.
function attributeRow(measure, g) {
  const entry = measure && measure.attributes ? measure.attributes[g] : null;
  if (!entry) return '—';
  if (Number.isFinite(entry.meanAngleDeg)) return `${entry.meanAngleDeg.toFixed(2)}° mean · ${entry.maxAngleDeg.toFixed(1)}° max`;
  return `${number(entry.rms)} rms / ${number(entry.max)} max`;
}

// The diagonal the side's errors are relative to: our measure's, else the heat map's (the same box).
function diagonalOf(side) {
  return side.measure ? side.measure.diagonal : side.heat ? side.heat.diagonal : NaN;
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

const OWN_ESTIMATE_NOTE = 'Each simplifier\'s own figure, converted from its largest-extent units: LODkit\'s largest collapse cost, √(quadric / area); meshoptimizer\'s result_error. Both weigh in the attributes with their weights, each in its own metric, so they are not comparable with each other; our measure below is.';

// Rows: [label, (side, name) => text, note for the label's title]. A side that is unavailable fills its
// column with the reason.
function rows(layout, stats) {
  const list = [
    [`triangles (target ${stats.targetTriangles.toLocaleString('en-US')})`, (s) => triangleCount(s, stats.targetTriangles)],
    ['vertices', (s) => (s.vertices !== undefined ? s.vertices.toLocaleString('en-US') : '—')],
    ['time (worker, ms)', (s) => (Number.isFinite(s.timeMs) ? s.timeMs.toFixed(0) : '—')],
    ['own error estimate (% of diagonal)', (s) => percent(s.reportedErrorAbsolute, diagonalOf(s)), OWN_ESTIMATE_NOTE],
    ['geometric RMS (our measure, % of diagonal)', (s) => (s.measure ? percent(s.measure.geometricRms, s.measure.diagonal) : s.measureNote || '—')],
    ['Hausdorff (our measure, % of diagonal)', (s) => (s.measure ? percent(s.measure.hausdorff, s.measure.diagonal) : s.measureNote || '—')],
  ];
  if (stats.equalCount) {
    const { triangles } = stats.equalCount;
    list.push([`geometric RMS at ${triangles.toLocaleString('en-US')} triangles (error curve, % of diagonal)`, (s, name) => equalCountError(stats.equalCount, name)]);
  }
  layout.forEach((group, g) => {
    const [label, note] = ATTRIBUTE_ROWS[group.kind] || [`${group.kind} error (our measure)`, ''];
    // A second UV set (TEXCOORD_1, three's uv1) gets a row of its own.
    list.push([group.name === 'uv1' ? label.replace('texcoord', 'texcoord 1') : label, (s) => attributeRow(s.measure, g), note]);
  });
  list.push(['heat map max (vertex distance, % of diagonal)', (s) => (s.heat ? percent(s.heat.max, s.heat.diagonal) : '—')]);
  list.push(['heat map RMS (vertex distance, % of diagonal)', (s) => (s.heat ? percent(s.heat.rms, s.heat.diagonal) : '—')]);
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
  for (const [label, format, note] of rows(layout, stats)) {
    const row = document.createElement('tr');
    const name = document.createElement('td');
    name.textContent = label;
    if (note) name.title = note;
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
          cell.title = `${side.stopNote || 'stopped more than 5 % above the target'}. Compare the errors at equal triangle counts (below, after the plot).`;
        }
      }
      row.append(cell);
    }
    tbody.append(row);
  }
}
