// main.js - the dashboard's entry point: the page state (airfoil input,
// recipe, last results), loading an airfoil (bundled example, file picked
// or dropped, pasted text), the debounced re-run that keeps the last
// result on screen while the next one runs, the tabs, the downloads, and
// window.cfacs, the read-only handle the end-to-end tests and curious
// users can look at (plotted series, state, render counters).

import 'uplot/dist/uPlot.min.css';
import './style.css';
import { Api, ApiError } from './api.js';
import { $, clearErrors, download, el, placeErrors } from './dom.js';
import { EXAMPLES } from './examples.js';
import { lednicer, report } from './format.js';
import { plotRange, plotSeries, resizeAll, setRegion } from './plots.js';
import { defaultStep, readUrl, recipeOf, writeUrl } from './recipe.js';
import { drawPlots, drawTables } from './smooth_view.js';
import { compareStep, drawCompare } from './compare_view.js';
import { Study, sweepOf } from './study_view.js';
import { renderSteps, setSegment } from './steps.js';

const DEBOUNCE_MS = 250;

const params = new URLSearchParams(location.search);
const api = new Api(params.get('api') || '', (s, attempt) =>
    status(s > 0 ? `The daemon is busy; trying again in ${s} s (attempt ${attempt}).`
        : `Connected to ${api.base || location.origin} (answered after ${attempt} ` +
          `polite ${attempt === 1 ? 'retry' : 'retries'}).`));

// The access token: typed in, kept in sessionStorage for this tab only
// (never in the URL, which may be shared).
const TOKEN_KEY = 'cfacs-token';
api.setToken(sessionStorage.getItem(TOKEN_KEY) || '');
document.getElementById('token-form').addEventListener('submit', (ev) => {
    ev.preventDefault();
    const t = document.getElementById('token').value;
    api.setToken(t);
    if (t.trim())
        sessionStorage.setItem(TOKEN_KEY, t.trim());
    else
        sessionStorage.removeItem(TOKEN_KEY);
    document.getElementById('token').value = '';
    location.reload(); // every request again, with the token
});

const state = {
    airfoil: null,      // AirfoilInput sent with every request
    example: null,      // its example name, when it is one
    steps: [defaultStep('upper')],
    selected: 0,        // the step compare, study and dragging act on
    input: null,        // analysis document of the airfoil
    result: null,       // last result document
    resultRecipe: null, // the recipe that made it
    presets: [],
    seq: 0,             // run counter: answers of older runs are dropped
    compare: null,      // last comparison document
};

const cfacs = window.cfacs = {
    state, plotSeries, plotRange, renders: 0, runs: 0, errors: 0, compares: 0, last: null,
    firstResultMs: null, study: null,
};

function status(text) {
    $('#status').textContent = text;
}

function runStatus(text) {
    $('#run-status').textContent = text;
}

function showError(e, slot, rewrite) {
    if (!(e instanceof ApiError))
        throw e;
    const left = placeErrors(e.fieldErrors, rewrite);
    const where = $(slot);
    const hint = e.status === 401
        ? ['The daemon asks for an access token: enter one at the top.']
        : e.status === 403 ? ['The token lacks the scope this needs.'] : [];
    where.textContent = [e.message, ...hint, ...left].join(' ');
}

function rendered(kind) {
    cfacs.renders++;
    cfacs.last = kind;
    if (kind === 'error')
        cfacs.errors++;
    else if (kind === 'compare')
        cfacs.compares++;
    document.dispatchEvent(new CustomEvent('cfacs:rendered', { detail: { kind } }));
}

// --------------------------------------------------------------- plots

function redraw() {
    if (!state.input)
        return;
    drawPlots(state.input, state.result, {
        kind: $('#kappa-kind').value,
        symlog: $('#symlog').checked,
        onSelect: $('#drag-segment').checked ? (lo, hi) => {
            if (setSegment($('#steps'), state.steps, state.selected, lo, hi))
                recipeChanged();
        } : null,
    });
}

// ------------------------------------------------------------- running

function updateUrl() {
    const job = cfacs.study && cfacs.study.job ? cfacs.study.job.id : null;
    history.replaceState(null, '', location.pathname + location.search +
        writeUrl(state.steps, state.example, job));
}

function recipeChanged() {
    updateUrl();
    if ($('#auto-run').checked)
        schedule();
}

let timer = null;
function schedule() {
    clearTimeout(timer);
    timer = setTimeout(run, DEBOUNCE_MS);
}

async function run() {
    clearTimeout(timer);
    if (!state.airfoil)
        return;
    const seq = ++state.seq;
    const recipe = recipeOf(state.steps);
    runStatus(state.result ? 'Running… (the last result stays on screen)' : 'Running…');
    const t0 = performance.now();
    try {
        const r = await api.smooth(state.airfoil, recipe);
        if (seq !== state.seq)
            return;
        clearErrors($('aside'));
        $('#run-error').textContent = '';
        state.result = r.body;
        state.resultRecipe = recipe;
        cfacs.runs++;
        redraw();
        drawTables(r.body);
        for (const b of document.querySelectorAll('[id^="dl-"]'))
            b.disabled = false;
        const ms = performance.now() - t0;
        runStatus(`Result of ${recipe.steps.length} step(s) in ${ms.toFixed(0)} ms.`);
        if (cfacs.firstResultMs === null)
            cfacs.firstResultMs = performance.now();
        rendered('result');
    } catch (e) {
        if (seq !== state.seq)
            return;
        clearErrors($('aside'));
        showError(e, '#run-error');
        runStatus(state.result ? 'The last run failed; the plots show the result before it.'
            : 'The run failed.');
        rendered('error');
    }
}

// ------------------------------------------------------------- airfoil

async function loadAirfoil(airfoil, label, example) {
    clearErrors($('aside'));
    $('#run-error').textContent = '';
    try {
        const r = await api.curvature(airfoil);
        state.airfoil = airfoil;
        state.example = example || null;
        state.input = r.body;
        state.result = null;
        state.compare = null;
        const n = r.body.airfoil.upper.length + r.body.airfoil.lower.length - 1;
        $('#airfoil-name').textContent = `${r.body.airfoil.name || label || '(no name)'}: ${n} points` +
            (r.body.warnings.length ? ` (${r.body.warnings.join(' ')})` : '');
        redraw();
        rendered('input');
        recipeChanged();
        await run();
    } catch (e) {
        showError(e, '[data-error-for="/airfoil"]', (p) => (p.startsWith('/airfoil') ? '/airfoil' : p));
        rendered('error');
    }
}

function loadText(text, name, format) {
    return loadAirfoil({ text, format: format || 'auto' }, name);
}

function loadExample(name) {
    const ex = EXAMPLES.find((e) => e.name === name);
    if (ex) {
        $('#example').value = name;
        return loadAirfoil({ text: ex.text }, name, name);
    }
    return null;
}

async function readFile(file) {
    if (file.size > 16 * 1024 * 1024) {
        $('[data-error-for="/airfoil"]').textContent = `${file.name} is larger than 16 MiB.`;
        return;
    }
    await loadText(await file.text(), file.name, $('#format').value);
}

// --------------------------------------------------------------- steps

function renderRecipe() {
    renderSteps($('#steps'), state.steps, {
        onChange: recipeChanged,
        selected: () => state.selected,
        onSelect: (k, redrawList) => {
            state.selected = k;
            if (redrawList)
                renderRecipe();
        },
    });
}

function applyPreset(name) {
    if (name === '(one step)')
        state.steps = [defaultStep('upper')];
    else {
        const p = state.presets.find((q) => q.name === name);
        if (!p)
            return;
        state.steps = p.steps.map((s) => JSON.parse(JSON.stringify(s)));
    }
    state.selected = 0;
    renderRecipe();
    recipeChanged();
}

// ----------------------------------------------------------- downloads

function baseName() {
    const n = (state.result && state.result.airfoil.name) || state.example || 'airfoil';
    return n.replace(/\.dat$/i, '').replace(/[^A-Za-z0-9._-]+/g, '_') + '_smoothed';
}

async function downloadSelig(asLednicer) {
    try {
        const r = await api.smoothSelig(state.airfoil, state.resultRecipe);
        if (!asLednicer) {
            download(`${baseName()}.dat`, r.body, 'text/plain');
            return;
        }
        // the title line exactly as the daemon writes it
        const title = state.result.airfoil.name ? r.body.slice(0, r.body.indexOf('\n')) : null;
        download(`${baseName()}_lednicer.dat`, lednicer(state.result, title), 'text/plain');
    } catch (e) {
        showError(e, '#run-error');
    }
}

// ---------------------------------------------------------------- tabs

function selectTab(tab) {
    for (const t of document.querySelectorAll('[role="tab"]')) {
        const on = t === tab;
        t.setAttribute('aria-selected', String(on));
        t.tabIndex = on ? 0 : -1;
        $('#' + t.getAttribute('aria-controls')).hidden = !on;
    }
    tab.focus();
    resizeAll();
}

function setupTabs() {
    const tabs = [...document.querySelectorAll('[role="tab"]')];
    tabs.forEach((t, i) => {
        t.addEventListener('click', () => selectTab(t));
        t.addEventListener('keydown', (ev) => {
            const d = { ArrowRight: 1, ArrowLeft: -1 }[ev.key];
            if (d)
                selectTab(tabs[(i + d + tabs.length) % tabs.length]);
            else if (ev.key === 'Home')
                selectTab(tabs[0]);
            else if (ev.key === 'End')
                selectTab(tabs[tabs.length - 1]);
        });
    });
}

// --------------------------------------------------- compare and study

async function runCompare() {
    const step = state.steps[state.selected];
    $('#compare-error').textContent = '';
    $('[data-error-for="/methods"]').textContent = '';
    clearErrors($('aside'));
    if (!state.airfoil)
        return;
    if (!step || step.surface === 'le') {
        $('#compare-error').textContent = 'Select an upper or lower step to compare.';
        return;
    }
    const methods = [...document.querySelectorAll('input[name="cmp-method"]:checked')]
        .map((i) => i.value);
    try {
        const r = await api.compare(state.airfoil, compareStep(step), methods);
        state.compare = r.body;
        drawCompare(r.body, { symlog: $('#symlog').checked });
        rendered('compare');
    } catch (e) {
        // a step field's error lands at that field of the selected step
        showError(e, '#compare-error', (p) => (p.startsWith('/step/')
            ? `/recipe/steps/${state.selected}/${p.slice(6)}` : p));
        rendered('error');
    }
}

async function runStudy() {
    $('#study-error').textContent = '';
    clearErrors($('aside'));
    if (!state.airfoil)
        return;
    const k = state.selected;
    const body = { airfoil: state.airfoil, recipe: recipeOf(state.steps),
        sweep: sweepOf(k, $('#study-eps').value, $('#study-seg').value, state.steps[k]),
        name: `dashboard study of ${state.example || 'an airfoil'}` };
    try {
        await cfacs.study.launch(body, k);
        updateUrl();
    } catch (e) {
        showError(e, '#study-error', (p) => (p.startsWith('/sweep') ? '/sweep' : p));
    }
}

// --------------------------------------------------------------- setup

function setupControls() {
    for (const ex of EXAMPLES)
        $('#example').append(el('option', { value: ex.name }, `${ex.name} (${ex.label})`));
    $('#example').addEventListener('change', (ev) => loadExample(ev.target.value));
    $('#file').addEventListener('change', (ev) => ev.target.files[0] && readFile(ev.target.files[0]));
    $('#use-paste').addEventListener('click', () => loadText($('#paste').value, 'pasted', $('#format').value));
    document.addEventListener('dragover', (ev) => ev.preventDefault());
    document.addEventListener('drop', (ev) => {
        ev.preventDefault();
        const f = ev.dataTransfer && ev.dataTransfer.files[0];
        if (f)
            readFile(f);
    });
    $('#add-step').addEventListener('click', () => {
        const last = state.steps[state.steps.length - 1];
        state.steps.push(defaultStep(last && last.surface === 'upper' ? 'lower' : 'upper'));
        state.selected = state.steps.length - 1;
        renderRecipe();
        recipeChanged();
    });
    $('#run').addEventListener('click', run);
    $('#apply-preset').addEventListener('click', () => applyPreset($('#preset').value));
    for (const b of document.querySelectorAll('[data-region]'))
        b.addEventListener('click', () => setRegion(b.dataset.region));
    for (const id of ['#symlog', '#kappa-kind', '#drag-segment'])
        $(id).addEventListener('change', () => {
            redraw();
            if (state.compare)
                drawCompare(state.compare, { symlog: $('#symlog').checked });
        });
    $('#dl-selig').addEventListener('click', () => downloadSelig(false));
    $('#dl-lednicer').addEventListener('click', () => downloadSelig(true));
    $('#dl-json').addEventListener('click', () => download(`${baseName()}.json`,
        JSON.stringify(state.result), 'application/json'));
    $('#dl-report').addEventListener('click', () => download(`${baseName()}_report.md`,
        report(state.result, state.resultRecipe), 'text/markdown'));
    $('#compare-run').addEventListener('click', runCompare);
    $('#study-run').addEventListener('click', runStudy);
    $('#study-cancel').addEventListener('click', () => cfacs.study.cancel());
    window.addEventListener('resize', resizeAll);
    setupTabs();
}

async function start() {
    setupControls();
    cfacs.study = new Study(api, { input: () => state.input,
        error: (e) => showError(e, '#study-error') });
    const url = readUrl(location);
    if (url.steps)
        state.steps = url.steps;
    renderRecipe();
    try {
        const r = await api.presets();
        state.presets = r.body.presets;
        status(`Connected to ${api.base || location.origin}.`);
    } catch (e) {
        status(`The daemon does not answer: ${e.message}`);
    }
    $('#preset').replaceChildren(el('option', { value: '(one step)' }, 'one upper step'),
        ...state.presets.map((p) => el('option', { value: p.name }, `${p.name}: ${p.description}`)));
    const first = url.example && EXAMPLES.some((e) => e.name === url.example) ? url.example : null;
    if (first)
        await loadExample(first);
    if (url.job) {
        selectTab($('#tab-study'));
        cfacs.study.resume(url.job);
    }
}

start();
