// study_view.js - the trade study: a sweep of the selected step's epsilon
// (and segment, for an upper or lower step) posted as a queued job,
// polled until it ends (progress bar, rows filled as variants finish),
// cancelled on request; the variants in a table sortable by every column
// and a scatter of the largest geometry change against the roughness
// reduction; a clicked variant's curvature overlaid on the input's.

import { $, el, num } from './dom.js';
import { PALETTE, chordChart, scatterChart } from './plots.js';
import { parseList } from './recipe.js';

const POLL_MS = 250;

// The sweep of POST /v1/jobs for step k: {"/steps/k/epsilon": [...],
// "/steps/k/segment": [[x0, x1], ...]}.
export function sweepOf(k, epsText, segText, step) {
    const sweep = { [`/steps/${k}/epsilon`]: parseList(epsText) };
    const segs = segText.split(';').map((s) => parseList(s)).filter((s) => s.length);
    if (segs.length && step.surface !== 'le')
        sweep[`/steps/${k}/segment`] = segs;
    return sweep;
}

function stepOf(row, k) {
    return row.steps ? row.steps[k] : null;
}

function columns(k) {
    const st = (r) => stepOf(r, k) || {};
    return [
        { key: 'variant', label: 'variant', value: (r) => r.variant },
        { key: 'epsilon', label: 'ε', value: (r) => r.parameters[`/steps/${k}/epsilon`] },
        { key: 'segment', label: 'segment', value: (r) => {
            const s = r.parameters[`/steps/${k}/segment`];
            return s ? s.join('–') : null;
        } },
        { key: 'state', label: 'state', value: (r) => r.state },
        { key: 'outcome', label: 'outcome', value: (r) => st(r).outcome },
        { key: 'max_change', label: 'max change', value: (r) => r.max_change },
        { key: 'eps_ach', label: 'ε achieved', value: (r) => st(r).epsilon_achieved },
        { key: 'rough_before', label: 'roughness before', value: (r) => st(r).roughness_before },
        { key: 'rough_after', label: 'roughness after', value: (r) => st(r).roughness_after },
        { key: 'reduction', label: 'roughness reduction', value: (r) => reduction(st(r)) },
    ];
}

function reduction(s) {
    return s && s.roughness_after > 0 ? s.roughness_before / s.roughness_after : null;
}

function compare(a, b) {
    if (a === b)
        return 0;
    if (a === null || a === undefined)
        return 1;
    if (b === null || b === undefined)
        return -1;
    return typeof a === 'number' && typeof b === 'number' ? a - b : String(a).localeCompare(String(b));
}

export class Study {
    constructor(api, hooks) {
        this.api = api;
        this.hooks = hooks; // {input(), status(text), error(ApiError)}
        this.job = null;
        this.rows = [];
        this.stepIndex = 0;
        this.sort = { key: 'variant', dir: 1 };
        this.overlay = new Map(); // variant -> curvature series
        this.timer = null;
        this.epoch = 0; // bumped by launch and cancel: older poll answers are dropped
    }

    async launch(body, stepIndex) {
        this.stop();
        this.epoch++;
        this.stepIndex = stepIndex;
        this.rows = [];
        this.overlay.clear();
        this.surface = body.recipe.steps[stepIndex].surface === 'lower' ? 'lower' : 'upper';
        const r = await this.api.submitJob(body);
        this.job = r.body;
        $('#study-cancel').disabled = false;
        this.render();
        this.poll();
    }

    // Follows the job id (from a shared URL): the swept step is the one
    // the rows' parameters name.
    resume(id) {
        this.stop();
        this.epoch++;
        this.job = { id, state: 'queued', progress: { total: 0, done: 0, succeeded: 0, failed: 0 } };
        this.rows = [];
        this.overlay.clear();
        this.stepIndex = null;
        this.poll();
    }

    stop() {
        if (this.timer)
            clearTimeout(this.timer);
        this.timer = null;
    }

    async poll() {
        if (!this.job)
            return;
        const id = this.job.id;
        const epoch = this.epoch;
        try {
            const r = await this.api.jobResult(id);
            if (!this.job || this.job.id !== id)
                return;
            if (epoch !== this.epoch) {
                // answered before a cancel: poll again for the state after it
                this.timer = setTimeout(() => this.poll(), 0);
                return;
            }
            this.job = r.body.job;
            this.rows = r.body.rows;
            if (this.stepIndex === null) {
                const key = Object.keys((this.rows[0] || {}).parameters || {})[0] || '/steps/0/';
                this.stepIndex = Number((/^\/steps\/(\d+)\//.exec(key) || [0, 0])[1]);
            }
            this.render();
        } catch (e) {
            this.hooks.error(e);
            if (e.status === 404) { // purged, or never was
                this.job = null;
                return;
            }
        }
        const s = this.job && this.job.state;
        const live = s === 'queued' || s === 'running';
        $('#study-cancel').disabled = !live;
        if (live)
            this.timer = setTimeout(() => this.poll(), POLL_MS);
    }

    async cancel() {
        if (!this.job)
            return;
        this.epoch++;
        try {
            const r = await this.api.cancelJob(this.job.id);
            this.epoch++; // polls sent while the cancel ran may predate it
            this.job = r.body;
        } catch (e) {
            if (e.status !== 409) // already ended: the poll shows it
                this.hooks.error(e);
        }
        this.render();
    }

    async toggleOverlay(variant) {
        if (this.overlay.has(variant)) {
            this.overlay.delete(variant);
            this.drawOverlay();
            return;
        }
        const row = this.rows.find((r) => r.variant === variant);
        if (!row || row.state !== 'succeeded')
            return;
        try {
            const r = await this.api.variant(this.job.id, variant);
            const sw = r.body.steps[this.stepIndex];
            this.surface = sw && sw.surface === 'lower' ? 'lower' : 'upper'; // an LE step: upper
            const c = r.body.curvature[this.surface];
            this.overlay.set(variant, { x: c.x, y: c.analytic_after });
            this.drawOverlay();
        } catch (e) {
            this.hooks.error(e);
        }
    }

    drawOverlay() {
        const input = this.hooks.input();
        if (!input)
            return;
        const c = input.curvature[this.surface];
        const series = [{ label: `${this.surface} input`, color: PALETTE[6], dash: [6, 4],
            x: c.x, y: c.analytic_before }];
        let k = 0;
        for (const [v, s] of this.overlay)
            series.push({ label: `variant ${v}`, color: PALETTE[k++ % 6], width: 2, ...s });
        chordChart('variants', $('#plot-variants'), series, { title: 'Variants\u2019 curvature',
            ylabel: 'curvature', symlog: true });
        for (const tr of document.querySelectorAll('#variants tbody tr'))
            tr.setAttribute('aria-selected', String(this.overlay.has(Number(tr.dataset.variant))));
    }

    sorted() {
        const col = columns(this.stepIndex).find((c) => c.key === this.sort.key);
        return [...this.rows].sort((a, b) => this.sort.dir * compare(col.value(a), col.value(b)) ||
            a.variant - b.variant);
    }

    render() {
        const job = this.job;
        if (!job)
            return;
        const p = job.progress;
        const bar = $('#study-progress');
        bar.max = p.total || 1;
        bar.value = p.done;
        $('#study-state').textContent = `job ${job.id}: ${job.state}, ${p.done} of ${p.total} ` +
            `variants done (${p.succeeded} succeeded, ${p.failed} failed)`;
        this.renderTable();
        const pts = this.rows.map((r) => ({ x: r.max_change, y: reduction(stepOf(r, this.stepIndex)),
            variant: r.variant }));
        scatterChart('scatter', $('#plot-scatter'), pts, { title: 'Variants',
            xlabel: 'max geometry change', ylabel: 'roughness reduction',
            onPick: (i) => this.toggleOverlay(pts[i].variant) });
    }

    renderTable() {
        const cols = columns(this.stepIndex);
        const table = $('#variants');
        const caption = table.querySelector('caption');
        const head = el('tr', {}, cols.map((c) => {
            const active = this.sort.key === c.key;
            return el('th', { scope: 'col', 'aria-sort': active ? (this.sort.dir > 0 ? 'ascending'
                : 'descending') : 'none' }, el('button', { type: 'button', class: 'sort',
                dataset: { key: c.key }, onclick: () => {
                    this.sort = { key: c.key, dir: active ? -this.sort.dir : 1 };
                    this.renderTable();
                } }, c.label, active ? (this.sort.dir > 0 ? ' ▲' : ' ▼') : ''));
        }));
        const body = el('tbody', {}, this.sorted().map((r) => el('tr', {
            dataset: { variant: String(r.variant) }, tabindex: '0',
            'aria-selected': String(this.overlay.has(r.variant)),
            onclick: () => this.toggleOverlay(r.variant),
            onkeydown: (ev) => {
                if (ev.key === 'Enter' || ev.key === ' ') {
                    ev.preventDefault();
                    this.toggleOverlay(r.variant);
                }
            } }, cols.map((c) => {
            const v = c.value(r);
            return el('td', { dataset: { key: c.key, ...(typeof v === 'number' ? { value: String(v) } : {}) } }, typeof v === 'number' ? num(v) : (v ?? '–'));
        }))));
        table.replaceChildren(...(caption ? [caption] : []), el('thead', {}, head), body);
    }
}
