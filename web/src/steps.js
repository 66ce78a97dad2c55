// steps.js - the recipe builder: one fieldset per step (surface, method,
// epsilon on a log slider with its exact value beside it, segment,
// thickness stations, knot reduction, LE options), buttons to select,
// move up or down and remove a step. Each field carries the JSON pointer
// of its value (data-pointer) so the daemon's field errors land there.
// Structural changes rebuild the list; value changes only update the
// step and call onChange, so the focus stays where it is.

import { el } from './dom.js';
import { EPS_LOG_MAX, EPS_LOG_MIN, METHODS, SURFACES, defaultStep, kindOf, parseList } from './recipe.js';

let uid = 0;

function field(pointer, label, control, extra) {
    const id = control.id || (control.id = `f${++uid}`);
    return el('div', { class: 'field', dataset: { pointer } },
        el('label', { for: id }, label), el('span', { class: 'ctl' }, control, extra || null),
        el('span', { class: 'field-error', role: 'alert', id: id + '-err' }));
}

function epsilonField(step, ptr, changed) {
    const value = el('input', { type: 'number', step: 'any', min: '0', max: '100',
        value: String(step.epsilon ?? ''), 'aria-label': 'epsilon value', size: 8 });
    const slider = el('input', { type: 'range', min: String(EPS_LOG_MIN), max: String(EPS_LOG_MAX),
        step: '0.05', 'aria-label': 'epsilon, log scale',
        value: String(Math.log10(step.epsilon > 0 ? step.epsilon : 0.001)) });
    slider.addEventListener('input', () => {
        const v = Number(Math.pow(10, Number(slider.value)).toPrecision(3));
        value.value = String(v);
        step.epsilon = v;
        changed();
    });
    value.addEventListener('input', () => {
        const v = value.value === '' ? undefined : Number(value.value);
        step.epsilon = v;
        if (v > 0)
            slider.value = String(Math.min(EPS_LOG_MAX, Math.max(EPS_LOG_MIN, Math.log10(v))));
        changed();
    });
    const f = field(`${ptr}/epsilon`, 'epsilon (% chord)', slider, value);
    f.classList.add('eps');
    return f;
}

function segmentField(step, ptr, changed) {
    const seg = step.segment || [0, 1];
    const mk = (i, label) => {
        const inp = el('input', { type: 'number', step: 'any', min: '0', max: '1', size: 6,
            value: String(seg[i]), 'aria-label': label, dataset: { seg: String(i) } });
        inp.addEventListener('input', () => {
            step.segment = [...(step.segment || [0, 1])];
            step.segment[i] = Number(inp.value);
            changed();
        });
        return inp;
    };
    const a = mk(0, 'segment start x');
    const wrap = el('span', {}, a, ' to ', mk(1, 'segment end x'));
    const f = field(`${ptr}/segment`, 'segment', wrap);
    f.querySelector('label').htmlFor = a.id || (a.id = `f${++uid}`);
    return f;
}

function thicknessField(step, ptr, changed) {
    const t = step.thickness || {};
    const at = el('input', { type: 'text', size: 12, value: (t.at || []).join(', '),
        placeholder: 'e.g. 0.3, 0.6' });
    const max = el('input', { type: 'checkbox', checked: !!t.max, 'aria-label': 'also at maximum thickness' });
    const update = () => {
        const list = parseList(at.value);
        const th = {};
        if (list.length)
            th.at = list;
        if (max.checked)
            th.max = true;
        if (step.thickness && step.thickness.mode)
            th.mode = step.thickness.mode;
        step.thickness = Object.keys(th).length ? th : undefined;
        changed();
    };
    at.addEventListener('change', update);
    max.addEventListener('change', update);
    return field(`${ptr}/thickness`, 'thickness stations x', at,
        el('label', {}, max, ' max'));
}

function knotField(step, ptr, changed) {
    const kr = step.knot_reduction ?? 'auto';
    const sel = el('select', {}, ['auto', 'off', 'fixed'].map((v) =>
        el('option', { value: v, selected: (typeof kr === 'number' ? 'fixed' : kr) === v }, v)));
    const n0 = el('input', { type: 'number', min: '1', step: '1', size: 5, 'aria-label': 'n0',
        value: typeof kr === 'number' ? String(kr) : '', hidden: typeof kr !== 'number' });
    const update = () => {
        n0.hidden = sel.value !== 'fixed';
        if (sel.value === 'fixed')
            step.knot_reduction = n0.value === '' ? undefined : Number(n0.value);
        else
            step.knot_reduction = sel.value === 'auto' ? undefined : 'off';
        changed();
    };
    sel.addEventListener('change', update);
    n0.addEventListener('input', update);
    return field(`${ptr}/knot_reduction`, 'knot reduction', sel, n0);
}

function selectField(step, key, ptr, label, options, changed, structural) {
    const sel = el('select', {}, options.map((v) =>
        el('option', { value: v, selected: (step[key] ?? options[0]) === v }, v)));
    sel.addEventListener('change', () => {
        step[key] = sel.value;
        if (structural)
            structural();
        else
            changed();
    });
    return field(`${ptr}/${key}`, label, sel);
}

// Renders the steps into list (an <ol>). hooks: onChange() after a value
// changed, onSelect(k), and selected (the index of the selected step).
export function renderSteps(list, steps, hooks) {
    const rebuild = () => {
        renderSteps(list, steps, hooks);
        hooks.onChange();
    };
    list.replaceChildren();
    steps.forEach((step, k) => {
        const ptr = `/recipe/steps/${k}`;
        const changed = () => hooks.onChange();
        const kind = kindOf(step);
        const surfaceChanged = () => {
            const fresh = defaultStep(step.surface);
            for (const key of Object.keys(step))
                delete step[key];
            Object.assign(step, fresh);
            rebuild();
        };
        const parts = [selectField(step, 'surface', ptr, 'surface', SURFACES, changed, surfaceChanged)];
        if (kind !== 'le')
            parts.push(selectField(step, 'method', ptr, 'method', METHODS, changed, rebuild));
        parts.push(epsilonField(step, ptr, changed));
        if (kind !== 'le') {
            parts.push(segmentField(step, ptr, changed), thicknessField(step, ptr, changed));
            if (kind === 'cfacs')
                parts.push(knotField(step, ptr, changed));
        } else {
            const fix = el('input', { type: 'checkbox', checked: !!step.fix_le_point });
            fix.addEventListener('change', () => {
                step.fix_le_point = fix.checked || undefined;
                changed();
            });
            parts.push(field(`${ptr}/fix_le_point`, 'keep the LE point', fix));
        }
        const move = (d) => {
            const j = k + d;
            if (j < 0 || j >= steps.length)
                return;
            [steps[k], steps[j]] = [steps[j], steps[k]];
            if (hooks.selected() === k)
                hooks.onSelect(j, false);
            rebuild();
        };
        const selected = hooks.selected() === k;
        const tools = el('div', { class: 'row step-tools' },
            el('button', { type: 'button', 'aria-pressed': String(selected),
                onclick: () => { hooks.onSelect(k, true); } }, selected ? 'Selected' : 'Select'),
            el('button', { type: 'button', disabled: k === 0, 'aria-label': `Move step ${k + 1} up`,
                onclick: () => move(-1) }, '↑'),
            el('button', { type: 'button', disabled: k === steps.length - 1,
                'aria-label': `Move step ${k + 1} down`, onclick: () => move(1) }, '↓'),
            el('button', { type: 'button', disabled: steps.length === 1,
                'aria-label': `Remove step ${k + 1}`, onclick: () => {
                    steps.splice(k, 1);
                    if (hooks.selected() >= steps.length)
                        hooks.onSelect(steps.length - 1, false);
                    rebuild();
                } }, 'Remove'));
        list.append(el('li', { class: selected ? 'step selected' : 'step', dataset: { pointer: ptr } },
            el('fieldset', {}, el('legend', {}, `Step ${k + 1}`), tools, parts),
            el('span', { class: 'field-error', role: 'alert' })));
    });
}

// Sets the segment of step k to [lo, hi] (rounded to 4 decimals) and
// shows it in its inputs.
export function setSegment(list, steps, k, lo, hi) {
    const step = steps[k];
    if (!step || step.surface === 'le')
        return false;
    step.segment = [Number(lo.toFixed(4)), Number(hi.toFixed(4))];
    const li = list.children[k];
    for (const inp of li.querySelectorAll('input[data-seg]'))
        inp.value = String(step.segment[Number(inp.dataset.seg)]);
    return true;
}
