// smooth_view.js - the smoothing view: curvature, geometry and change
// plots of the input (from POST /v1/curvature) and of the last result
// (POST /v1/smooth), the per-step diagnostics table, the geometry summary
// and the run's warnings.

import { $, el, fillTable, num } from './dom.js';
import { PALETTE, chordChart } from './plots.js';
import { jumpSeries } from './jumps.js';

const UPPER = PALETTE[0];
const LOWER = PALETTE[1];

function points(list) {
    return { x: list.map((p) => p[0]), y: list.map((p) => p[1]) };
}

// The curvature series of a document's surface: kind "analytic" or
// "three_point", when "before" or "after".
function kappa(doc, surface, kind, when) {
    const c = doc.curvature[surface];
    const key = kind === 'analytic' ? `analytic_${when}` : when;
    return { x: c.x, y: c[key] };
}

// Draws the three chord plots. input: the analysis document of the input;
// result: the last result document or null; opts: {kind, symlog,
// onSelect}.
export function drawPlots(input, result, opts) {
    const curv = [];
    const geom = [];
    for (const [surface, color] of [['upper', UPPER], ['lower', LOWER]]) {
        curv.push({ label: `${surface} before`, color, dash: [6, 4],
            ...kappa(input, surface, opts.kind, 'before') });
        geom.push({ label: `${surface} before`, color, dash: [6, 4],
            ...points(input.airfoil[surface]) });
        if (result) {
            curv.push({ label: `${surface} after`, color, width: 2,
                ...kappa(result, surface, opts.kind, 'after') });
            geom.push({ label: `${surface} after`, color, width: 2,
                ...points(result.airfoil[surface]) });
        }
    }
    chordChart('curvature', $('#plot-curvature'), curv, { title: 'Curvature',
        ylabel: 'curvature', symlog: opts.symlog, onSelect: opts.onSelect });
    chordChart('geometry', $('#plot-geometry'), geom, { title: 'Geometry', ylabel: 'y / chord',
        height: 220 });
    const change = [];
    if (result)
        for (const [surface, color] of [['upper', UPPER], ['lower', LOWER]]) {
            const a = result.airfoil[surface];
            const b = input.airfoil[surface];
            if (a.length !== b.length)
                continue;
            change.push({ label: `${surface} Δy`, color, width: 2, x: a.map((p) => p[0]),
                y: a.map((p, i) => p[1] - b[i][1]) });
        }
    chordChart('change', $('#plot-change'), change, { title: 'Change (smoothed − input)',
        ylabel: 'Δy / chord', height: 200 });
    drawJumps(input, result);
}

// One chart per surface a step treated: the jumps before and after and
// the bounds ±|before|.
function drawJumps(input, result) {
    const found = result ? jumpSeries(input, result) : [];
    for (const [surface, color] of [['upper', UPPER], ['lower', LOWER]]) {
        const el = $(`#plot-jumps-${surface}`);
        const j = found.find((f) => f.surface === surface);
        if (!j) {
            chordChart(`jumps-${surface}`, el, [], { link: false });
            el.replaceChildren(Object.assign(document.createElement('p'), { className: 'note',
                textContent: `No ${surface} jumps: no ${surface} step in the recipe.` }));
            continue;
        }
        const bound = j.before.map(Math.abs);
        chordChart(`jumps-${surface}`, el, [
            { label: 'bound +|before|', color: PALETTE[6], width: 1, x: j.x, y: bound },
            { label: 'bound −|before|', color: PALETTE[6], width: 1, x: j.x, y: bound.map((v) => -v) },
            { label: 'before', color, points: 'hollow', x: j.x, y: j.before },
            { label: 'after', color, points: 'only', x: j.x, y: j.after },
        ], { title: `Third-derivative jumps, ${surface}`, ylabel: 'jump', symlog: true, height: 240 });
    }
}

function thicknessCell(st) {
    if (!st.thickness || !st.thickness.length)
        return '–';
    return st.thickness.map((t) => `x=${num(t.station, 3)}: ${num(t.before)} → ${num(t.after)}`).join('; ');
}

const STEP_COLUMNS = [
    { key: 'k', label: '#', render: (r) => String(r.k + 1) },
    { key: 'surface', label: 'surface', render: (r) => r.surface },
    { key: 'method', label: 'method', render: (r) => r.method },
    { key: 'outcome', label: 'outcome', render: (r) => el('span',
        { class: r.reached ? 'ok' : 'bad' }, r.outcome) },
    { key: 'epsilon_target', label: 'ε target' },
    { key: 'epsilon_achieved', label: 'ε achieved' },
    { key: 'theta', label: 'θ' },
    { key: 'n0', label: 'n0' },
    { key: 'max_abs_change', label: 'max change' },
    { key: 'roughness_before', label: 'roughness before' },
    { key: 'roughness_after', label: 'roughness after' },
    { key: 'curvature_extrema_before', label: 'extrema before' },
    { key: 'curvature_extrema_after', label: 'extrema after' },
    { key: 'thickness', label: 'thickness at stations', render: thicknessCell },
    { key: 'warnings', label: 'warnings', render: (r) => (r.warnings || []).join(' ') || '–' },
];

const SUMMARY_ROWS = [
    ['max_thickness', 'max thickness'], ['max_thickness_x', 'at x'],
    ['max_camber', 'max camber'], ['max_camber_x', 'at x'],
    ['le_radius', 'LE radius'], ['te_thickness', 'TE thickness'],
    ['te_angle_deg', 'TE angle (deg)'], ['area', 'area'],
];

export function drawTables(result) {
    fillTable($('#diagnostics'), STEP_COLUMNS,
        (result.steps || []).map((st, k) => ({ ...st, k })));
    fillTable($('#summary'), [{ key: 'label', label: 'quantity', render: (r) => r.label },
        { key: 'before', label: 'before' }, { key: 'after', label: 'after' },
        { key: 'change', label: 'change' }],
    SUMMARY_ROWS.map(([key, label]) => {
        const b = result.summary.before[key];
        const a = result.summary.after[key];
        return { label, before: b, after: a,
            change: typeof a === 'number' && typeof b === 'number' ? a - b : null };
    }));
    $('#warnings').replaceChildren(...result.warnings.map((w) => el('li', {}, w)));
}
