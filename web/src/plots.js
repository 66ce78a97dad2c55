// plots.js - the dashboard's charts, drawn with uPlot: chord plots
// (geometry, curvature, change, the comparison's and the trade study's
// curvature) that share their x range (zoom one, or pick the LE, midchord
// or TE region, and all follow) and a cursor, an optional symmetric-log
// (asinh) y axis for curvature, dragging a chord range on a plot as the
// segment of a step, and the trade study's scatter. Every chart keeps its
// series readable by the end-to-end tests (plotSeries).

import uPlot from 'uplot';

// Okabe-Ito, distinguishable with the common colour-vision deficiencies;
// "before" series are dashed as well, so the pairs never rely on colour.
export const PALETTE = ['#0072B2', '#D55E00', '#009E73', '#CC79A7', '#E69F00',
    '#56B4E9', '#000000', '#F0E442'];

export const REGIONS = {
    full: [0, 1],
    le: [0, 0.05],
    midchord: [0.05, 0.8],
    te: [0.8, 1],
};

const charts = new Map(); // name -> uPlot, every chart on the page
const linked = new Set(); // names of the chord plots sharing x
let region = REGIONS.full;
let syncing = false;

// Tick labels that stay readable from 1e-7 to 1e3.
function tickText(u, vals) {
    return vals.map((v) => {
        if (v == null)
            return '';
        const a = Math.abs(v);
        return a !== 0 && (a < 1e-3 || a >= 1e4) ? v.toExponential(1) : String(Number(v.toPrecision(4)));
    });
}

function chartWidth(el) {
    return Math.max(300, Math.floor(el.clientWidth || 600) - 8);
}

// Every linked chart to x range [lo, hi].
export function setChordRange(lo, hi) {
    region = [lo, hi];
    syncing = true;
    try {
        for (const name of linked) {
            const u = charts.get(name);
            if (u)
                u.setScale('x', { min: lo, max: hi });
        }
    } finally {
        syncing = false;
    }
}

export function setRegion(name) {
    const r = REGIONS[name] || REGIONS.full;
    setChordRange(r[0], r[1]);
}

// series: [{label, x: [], y: [], color, dash, width, points}]. Series
// with different x arrays are joined on the union of their x values
// (uPlot.join), gaps spanned.
function aligned(series) {
    const tables = series.map((s) => [Float64Array.from(s.x),
        s.y.map((v) => (v === null || !Number.isFinite(v) ? null : v))]);
    if (!tables.length)
        return [[]];
    return uPlot.join(tables);
}

function seriesOpts(s, k) {
    const o = {
        label: s.label,
        stroke: s.color || PALETTE[k % PALETTE.length],
        width: s.width || 1.5,
        spanGaps: true,
        dash: s.dash || undefined,
        points: { show: !!s.points, size: 5 },
    };
    if (s.points === 'only' || s.points === 'hollow') {
        o.paths = () => null;
        o.points = { show: true, size: 7, width: 1.5,
            fill: s.points === 'only' ? o.stroke : '#ffffff' };
    }
    return o;
}

// Draws (or redraws) the chord chart `name` in element el. opts: title,
// ylabel, symlog (asinh y), onSelect(lo, hi) for a dragged range (then
// dragging no longer zooms), link (default true: shares x with the other
// chord charts).
export function chordChart(name, el, series, opts = {}) {
    const old = charts.get(name);
    if (old) {
        old.destroy();
        charts.delete(name);
    }
    el.replaceChildren();
    const link = opts.link !== false;
    const hooks = {
        setScale: [(u, key) => {
            if (key !== 'x' || syncing || !link)
                return;
            const { min, max } = u.scales.x;
            if (min != null && max != null)
                setChordRange(min, max);
        }],
    };
    if (opts.onSelect)
        hooks.setSelect = [(u) => {
            if (u.select.width < 2)
                return;
            const lo = u.posToVal(u.select.left, 'x');
            const hi = u.posToVal(u.select.left + u.select.width, 'x');
            u.setSelect({ left: 0, top: 0, width: 0, height: 0 }, false);
            opts.onSelect(Math.max(0, lo), Math.min(1, hi));
        }];
    const u = new uPlot({
        title: opts.title,
        width: chartWidth(el),
        height: opts.height || 260,
        cursor: {
            sync: { key: 'chord' },
            drag: { x: true, y: false, setScale: !opts.onSelect },
        },
        scales: {
            x: { time: false, range: (u0, min, max) => (link ? region : [min, max]) },
            y: opts.symlog ? { distr: 4, asinh: 1 } : {},
        },
        axes: [{ label: 'x / chord' }, { label: opts.ylabel || '', size: 70, values: tickText }],
        legend: { live: true },
        series: [{ label: 'x' }, ...series.map(seriesOpts)],
        hooks,
    }, aligned(series), el);
    charts.set(name, u);
    if (link)
        linked.add(name);
    return u;
}

// The trade study's scatter: points (x[k], y[k]) with labels, sorted by x
// for uPlot; onPick(k) with the original index when a point is clicked.
export function scatterChart(name, el, points, opts = {}) {
    const old = charts.get(name);
    if (old) {
        old.destroy();
        charts.delete(name);
    }
    el.replaceChildren();
    const order = points.map((p, k) => k).filter((k) => Number.isFinite(points[k].x) &&
        Number.isFinite(points[k].y)).sort((a, b) => points[a].x - points[b].x);
    const data = [order.map((k) => points[k].x), order.map((k) => points[k].y)];
    const u = new uPlot({
        title: opts.title,
        width: chartWidth(el),
        height: opts.height || 260,
        cursor: { drag: { x: false, y: false }, points: { size: 10 } },
        scales: { x: { time: false } },
        axes: [{ label: opts.xlabel || '', values: tickText },
            { label: opts.ylabel || '', size: 70, values: tickText }],
        series: [{ label: opts.xlabel || 'x' },
            { label: opts.ylabel || 'y', stroke: PALETTE[0], paths: () => null,
                points: { show: true, size: 8, fill: PALETTE[0] } }],
    }, data, el);
    if (opts.onPick)
        u.over.addEventListener('click', () => {
            const i = u.cursor.idx;
            if (i != null && i >= 0 && i < order.length)
                opts.onPick(order[i]);
        });
    charts.set(name, u);
    return u;
}

export function resizeAll() {
    for (const u of charts.values()) {
        const el = u.root.parentElement;
        if (el)
            u.setSize({ width: chartWidth(el), height: u.height });
    }
}

// What chart `name` plots, read back from uPlot's own data table: one
// {label, x, y} per series, the points where it has a value (for the
// tests and for anyone reading the page); null when it is not drawn.
export function plotSeries(name) {
    const u = charts.get(name);
    if (!u)
        return null;
    const out = [];
    for (let j = 1; j < u.series.length; j++) {
        const x = [], y = [];
        u.data[j].forEach((v, i) => {
            if (v != null) {
                x.push(u.data[0][i]);
                y.push(v);
            }
        });
        out.push({ label: u.series[j].label, x, y });
    }
    return out;
}

// The x range chart `name` shows now.
export function plotRange(name) {
    const u = charts.get(name);
    return u ? [u.scales.x.min, u.scales.x.max] : null;
}
