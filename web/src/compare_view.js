// compare_view.js - the comparison view: the selected recipe step sent to
// POST /v1/compare with the chosen methods; the treated surface's
// analytic curvature before and after each method overlaid, and the table
// of outcomes, curvature bias by chord region, extrema, blending at the
// segment ends, thickness and time (docs/comparison.md).

import { $, el, fillTable, num } from './dom.js';
import { PALETTE, chordChart } from './plots.js';

// The compare request's step from a recipe step (upper/lower only): the
// fields CompareStep takes.
export function compareStep(step) {
    const out = { surface: step.surface, epsilon: step.epsilon };
    if (step.segment)
        out.segment = step.segment;
    if (step.thickness)
        out.thickness = { ...(step.thickness.at ? { at: step.thickness.at } : {}),
            ...(step.thickness.max ? { max: true } : {}) };
    if (step.knot_reduction !== undefined)
        out.knot_reduction = step.knot_reduction;
    return out;
}

function bias(m, region) {
    const b = (m.curvature_bias || []).find((r) => r.region === region);
    return b ? b.mean_change : null;
}

export function drawCompare(doc, opts) {
    const series = [{ label: 'before', color: PALETTE[6], dash: [6, 4],
        x: doc.airfoil.x, y: doc.airfoil.curvature }];
    doc.methods.forEach((m, k) => {
        series.push({ label: m.method, color: PALETTE[[0, 1, 2][k] ?? 3], width: 2,
            x: doc.airfoil.x, y: m.curvature });
    });
    chordChart('compare', $('#plot-compare'), series, {
        title: `Curvature of the ${doc.airfoil.surface} surface, ε = ${doc.step.epsilon}`,
        ylabel: 'curvature', symlog: opts.symlog });
    fillTable($('#compare-table'), [
        { key: 'method', label: 'method', render: (m) => m.method },
        { key: 'outcome', label: 'outcome', render: (m) => el('span',
            { class: m.step.reached ? 'ok' : 'bad' }, m.step.outcome) },
        { key: 'eps', label: 'ε achieved', render: (m) => num(m.step.epsilon_achieved) },
        { key: 'chg', label: 'max change', render: (m) => num(m.geometry.max_abs_change) },
        { key: 'le', label: 'bias LE', render: (m) => num(bias(m, 'le')) },
        { key: 'mid', label: 'bias midchord', render: (m) => num(bias(m, 'midchord')) },
        { key: 'te', label: 'bias TE', render: (m) => num(bias(m, 'te')) },
        { key: 'ext', label: 'extrema before → after', render: (m) =>
            `${m.curvature_extrema.surface_before} → ${m.curvature_extrema.surface_after}` },
        { key: 'blend', label: 'blending at segment ends', render: (m) =>
            (m.blending || []).map((b) => `${b.end} x=${num(b.x, 3)}: ${num(b.before)} → ` +
                `${num(b.after)}`).join('; ') || '–' },
        { key: 'thk', label: 'max thickness change', render: (m) => num(m.max_thickness.change) },
        { key: 'ms', label: 'time (ms)', render: (m) => num(m.elapsed_ms, 3) },
    ], doc.methods);
}
