// plot.mjs — the error-against-triangle-count chart as SVG, log–log (both quantities span decades), and
// reading a curve's error at a triangle count.

const SVG_NS = 'http://www.w3.org/2000/svg';
const WIDTH = 420;
const HEIGHT = 240;
const MARGIN = { left: 58, right: 12, top: 14, bottom: 36 };

function element(name, attributes, text) {
  const node = document.createElementNS(SVG_NS, name);
  for (const [key, value] of Object.entries(attributes)) node.setAttribute(key, String(value));
  if (text !== undefined) node.textContent = text;
  return node;
}

function logRange(values) {
  const positive = values.filter((value) => value > 0 && Number.isFinite(value));
  if (positive.length === 0) return [1, 10];
  let low = Math.log10(Math.min(...positive));
  let high = Math.log10(Math.max(...positive));
  if (high - low < 0.5) {
    low -= 0.25;
    high += 0.25;
  }
  return [Math.floor(low * 2) / 2, Math.ceil(high * 2) / 2];
}

function formatTick(exponent) {
  const value = 10 ** exponent;
  if (value >= 1e6) return `${+(value / 1e6).toPrecision(2)}M`;
  if (value >= 1e3) return `${+(value / 1e3).toPrecision(2)}k`;
  return `${+value.toPrecision(2)}`;
}

// series: [{ name, color, points: [{ triangles, error }] }]; errors ≤ 0 are not drawn (log scale).
// options: { yLabel, marker: triangles of the current result (drawn as a vertical line) }.
export function renderPlot(svg, series, { yLabel, marker } = {}) {
  svg.replaceChildren();
  svg.setAttribute('viewBox', `0 0 ${WIDTH} ${HEIGHT}`);
  const all = series.flatMap((s) => s.points);
  const [xLow, xHigh] = logRange(all.map((p) => p.triangles));
  const [yLow, yHigh] = logRange(all.map((p) => p.error));
  const plotWidth = WIDTH - MARGIN.left - MARGIN.right;
  const plotHeight = HEIGHT - MARGIN.top - MARGIN.bottom;
  const x = (triangles) => MARGIN.left + ((Math.log10(triangles) - xLow) / (xHigh - xLow)) * plotWidth;
  const y = (error) => MARGIN.top + (1 - (Math.log10(error) - yLow) / (yHigh - yLow)) * plotHeight;

  svg.append(element('rect', { x: MARGIN.left, y: MARGIN.top, width: plotWidth, height: plotHeight, class: 'plot-frame' }));
  for (let e = Math.ceil(xLow); e <= xHigh; e++) {
    svg.append(element('line', { x1: x(10 ** e), x2: x(10 ** e), y1: MARGIN.top, y2: MARGIN.top + plotHeight, class: 'plot-grid' }));
    svg.append(element('text', { x: x(10 ** e), y: HEIGHT - MARGIN.bottom + 14, class: 'plot-tick', 'text-anchor': 'middle' }, formatTick(e)));
  }
  for (let e = Math.ceil(yLow); e <= yHigh; e++) {
    svg.append(element('line', { x1: MARGIN.left, x2: MARGIN.left + plotWidth, y1: y(10 ** e), y2: y(10 ** e), class: 'plot-grid' }));
    svg.append(element('text', { x: MARGIN.left - 6, y: y(10 ** e) + 4, class: 'plot-tick', 'text-anchor': 'end' }, `1e${e}`));
  }
  svg.append(element('text', { x: MARGIN.left + plotWidth / 2, y: HEIGHT - 4, class: 'plot-label', 'text-anchor': 'middle' }, 'triangles'));
  svg.append(element('text', { x: 12, y: MARGIN.top + plotHeight / 2, class: 'plot-label', 'text-anchor': 'middle',
    transform: `rotate(-90 12 ${MARGIN.top + plotHeight / 2})` }, yLabel || 'error'));
  if (marker > 0) {
    svg.append(element('line', { x1: x(marker), x2: x(marker), y1: MARGIN.top, y2: MARGIN.top + plotHeight, class: 'plot-marker' }));
  }
  series.forEach((s, i) => {
    const points = s.points.filter((p) => p.error > 0 && p.triangles > 0).sort((a, b) => a.triangles - b.triangles);
    if (points.length > 1) {
      svg.append(element('polyline', { points: points.map((p) => `${x(p.triangles)},${y(p.error)}`).join(' '),
        fill: 'none', stroke: s.color, 'stroke-width': 2 }));
    }
    for (const p of points) {
      const dot = element('circle', { cx: x(p.triangles), cy: y(p.error), r: 3, fill: s.color, class: 'plot-point' });
      dot.append(element('title', {}, `${s.name}: ${p.triangles} triangles, error ${p.error.toExponential(3)}`));
      svg.append(dot);
    }
    svg.append(element('rect', { x: MARGIN.left + 10, y: MARGIN.top + 8 + 16 * i, width: 10, height: 10, fill: s.color }));
    svg.append(element('text', { x: MARGIN.left + 26, y: MARGIN.top + 17 + 16 * i, class: 'plot-legend' }, s.name));
  });
}

// Two triangle counts within this fraction of each other count as equal: a curve's point that close to a
// count gives its error there as measured.
export const CURVE_MATCH = 0.01;

// The error of a curve (points: [{ triangles, error }], any order) at `triangles`: the error of its point
// nearest the count when that lies within CURVE_MATCH of it ({ error, measuredAt }), else interpolated
// between the points on either side, linearly in log(error) against log(triangles) — the straight segment
// the log–log plot draws ({ error, between: [lower, upper] }). Null outside the curve: it is never
// extrapolated. Points with an error ≤ 0 are not on a log curve and are left out.
export function errorAt(points, triangles) {
  const curve = points.filter((p) => p.error > 0 && p.triangles > 0).sort((a, b) => a.triangles - b.triangles);
  let nearest = null;
  for (const p of curve) {
    if (!nearest || Math.abs(p.triangles - triangles) < Math.abs(nearest.triangles - triangles)) nearest = p;
  }
  if (!nearest) return null;
  if (Math.abs(nearest.triangles - triangles) <= CURVE_MATCH * triangles) return { error: nearest.error, measuredAt: nearest.triangles };
  const above = curve.findIndex((p) => p.triangles > triangles);
  if (above <= 0) return null;
  const low = curve[above - 1];
  const high = curve[above];
  const t = Math.log(triangles / low.triangles) / Math.log(high.triangles / low.triangles);
  return { error: Math.exp(Math.log(low.error) + t * Math.log(high.error / low.error)), between: [low.triangles, high.triangles] };
}
