#!/usr/bin/env node
// e2e.mjs - end-to-end tests of the dashboard in a real headless Chromium
// (Debian's /usr/bin/chromium, driven by playwright-core) against real
// daemons (BUILD/cfacsd on free 127.0.0.1 ports, started and stopped
// here). What the page plots is read back from its charts and compared
// with what BUILD/cfacs computes for the same airfoil and recipe (and its
// third-derivative jumps checked against CFACS's bounds); the
// downloads are compared with `cfacs smooth` byte for byte. Also: a
// field error placed at its field, the 503 Retry-After retry, region
// zoom on linked plots, dragging a segment, the recipe in the URL, the
// comparison view against `cfacs compare`, a trade study run to the end
// and its table sorted, a cancelled study, CORS from another origin (and
// its refusal without --cors-origins), keyboard tabs, labelled controls,
// and that the page asks for nothing but its daemons.
//
// Usage: node web/test/e2e.mjs [--build DIR] [--artifacts DIR]
//        [--update-docs]
// Screenshots go to the artifacts folder (default BUILD/web-e2e);
// --update-docs also writes docs/img/dashboard.png. Prints one line per
// failed check, the first-paint measurement (reported, not asserted), and
// "web-e2e: N passed, N failed". Exit 0 when all passed, 1 otherwise.

import { spawn, spawnSync } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { chromium } from 'playwright-core';

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..', '..');
const CHROMIUM = process.env.CFACS_CHROMIUM || '/usr/bin/chromium';
const argv = process.argv.slice(2);
const opt = (name, dflt) => {
    const i = argv.indexOf(name);
    return i >= 0 && i + 1 < argv.length ? argv[i + 1] : dflt;
};
const BUILD = path.resolve(ROOT, opt('--build', 'build'));
const ARTIFACTS = path.resolve(ROOT, opt('--artifacts', path.join(BUILD, 'web-e2e')));
const UPDATE_DOCS = argv.includes('--update-docs');
const AIRFOILS = path.join(ROOT, 'tests', 'data', 'airfoils');
const TIMEOUT = 60000;

let passed = 0;
let failed = 0;
function check(ok, what) {
    if (ok)
        passed++;
    else {
        failed++;
        console.log(`FAIL web-e2e: ${what}`);
    }
    return ok;
}

const tmp = fs.mkdtempSync(path.join(os.tmpdir(), 'cfacs-e2e-'));
const daemons = [];

// Starts BUILD/cfacsd on 127.0.0.1:0 with flags; resolves to its origin.
function startDaemon(name, flags = []) {
    const dir = fs.mkdtempSync(path.join(tmp, name + '-'));
    const log = fs.openSync(path.join(dir, 'cfacsd.log'), 'w');
    const child = spawn(path.join(BUILD, 'cfacsd'), ['--listen', '127.0.0.1:0', '--db',
        path.join(dir, 'x.db'), '--log-requests', 'off',
        // cfacsd refuses uid 0 unless told (CI runs as root)
        ...(process.getuid && process.getuid() === 0 ? ['--allow-root'] : []),
        ...flags],
    { stdio: ['ignore', 'pipe', log] });
    daemons.push({ child, log: path.join(dir, 'cfacsd.log') });
    return new Promise((resolve, reject) => {
        let out = '';
        const timer = setTimeout(() => reject(new Error(`${name}: no port in 10 s`)), 10000);
        child.stdout.on('data', (d) => {
            out += d;
            const m = /listening http:\/\/127\.0\.0\.1:(\d+)/.exec(out);
            if (m) {
                clearTimeout(timer);
                resolve({ origin: `http://127.0.0.1:${m[1]}`, child, log: path.join(dir, 'cfacsd.log') });
            }
        });
        child.on('exit', (code) => reject(new Error(`${name} exited (${code})`)));
    });
}

function cli(args) {
    const r = spawnSync(path.join(BUILD, 'cfacs'), args, { maxBuffer: 64 << 20 });
    if (r.status !== 0 && r.status !== 1)
        throw new Error(`cfacs ${args.join(' ')}: status ${r.status}: ${r.stderr}`);
    return r.stdout;
}

function cliSmooth(recipe, file, format) {
    const rf = path.join(tmp, `recipe-${Date.now()}-${Math.random()}.json`);
    fs.writeFileSync(rf, JSON.stringify(recipe));
    return cli(['smooth', '--recipe', rf, '--format', format, path.join(AIRFOILS, file)]);
}

function masked(doc) {
    return JSON.stringify(doc, (k, v) => (k === 'elapsed_ms' ? 0 : v));
}

// The non-null entries of a document's arrays, as a chart holds them.
function pairs(x, y) {
    const xs = [], ys = [];
    y.forEach((v, i) => {
        if (v !== null) {
            xs.push(x[i]);
            ys.push(v);
        }
    });
    return { x: xs, y: ys };
}

function sameSeries(got, want) {
    return !!got && got.x.length === want.x.length && got.x.every((v, i) => v === want.x[i]) &&
        got.y.every((v, i) => v === want.y[i]);
}

function series(list, label) {
    return (list || []).find((s) => s.label === label);
}

async function waitFor(page, fn, arg, what) {
    try {
        await page.waitForFunction(fn, arg, { timeout: TIMEOUT, polling: 20 });
        return true;
    } catch (e) {
        return check(false, `timed out waiting for ${what}`);
    }
}

// Runs action, then waits for the next smoothing result on the page.
async function nextRun(page, action, what) {
    const before = await page.evaluate(() => window.cfacs.runs);
    await action();
    return waitFor(page, (n) => window.cfacs.runs > n, before, `a result after ${what}`);
}

async function nextError(page, action, what) {
    const before = await page.evaluate(() => window.cfacs.errors);
    await action();
    return waitFor(page, (n) => window.cfacs.errors > n, before, `an error after ${what}`);
}

const steps = (page) => page.evaluate(() => JSON.parse(JSON.stringify(window.cfacs.state.steps)));
const plotted = (page, name) => page.evaluate((n) => window.cfacs.plotSeries(n), name);

async function downloadText(page, selector) {
    const [dl] = await Promise.all([page.waitForEvent('download', { timeout: TIMEOUT }),
        page.click(selector)]);
    const file = path.join(tmp, `dl-${Date.now()}`);
    await dl.saveAs(file);
    return { name: dl.suggestedFilename(), bytes: fs.readFileSync(file) };
}

async function shot(page, name) {
    fs.mkdirSync(ARTIFACTS, { recursive: true });
    const file = path.join(ARTIFACTS, name);
    await page.screenshot({ path: file, fullPage: true });
    return file;
}

// ------------------------------------------------------------- scenarios

async function firstPaint(ctx, A) {
    const page = await ctx.newPage();
    await page.goto(`${A.origin}/#example=nasasc2-0714.dat`);
    if (await waitFor(page, () => window.cfacs && window.cfacs.firstResultMs !== null, null,
        'the first result')) {
        const ms = await page.evaluate(() => window.cfacs.firstResultMs);
        const n = await page.evaluate(() => window.cfacs.state.input.airfoil.upper.length +
            window.cfacs.state.input.airfoil.lower.length - 1);
        console.log(`web-e2e: first paint of nasasc2-0714.dat (${n} points), new browser: ` +
            `${ms.toFixed(0)} ms from navigation to the plotted result (reported, not asserted)`);
    }
    // the same in a fresh page of the running browser, 5 times
    const times = [];
    for (let k = 0; k < 5; k++) {
        await page.goto('about:blank');
        await page.goto(`${A.origin}/#example=nasasc2-0714.dat`);
        if (!(await waitFor(page, () => window.cfacs && window.cfacs.firstResultMs !== null, null,
            'the first result')))
            break;
        times.push(await page.evaluate(() => window.cfacs.firstResultMs));
    }
    if (times.length)
        console.log(`web-e2e: first paint, page reloaded (browser running): ` +
            `${times.map((t) => t.toFixed(0)).join(', ')} ms`);
    await page.close();
}

async function loading(page, A) {
    await page.goto(`${A.origin}/`);
    await waitFor(page, () => window.cfacs && document.querySelector('#preset option'), null,
        'the page to start');
    // a picked file (Lednicer)
    let ok = await nextRun(page, () => page.setInputFiles('#file',
        path.join(AIRFOILS, 'clarky_lednicer.dat')), 'picking a file');
    if (ok) {
        const doc = JSON.parse(cliSmooth({ steps: [{ surface: 'upper', epsilon: 0.001,
            segment: [0, 1] }] }, 'clarky_lednicer.dat', 'json'));
        const got = series(await plotted(page, 'curvature'), 'upper after');
        check(sameSeries(got, pairs(doc.curvature.upper.x, doc.curvature.upper.analytic_after)),
            'picked clarky_lednicer.dat: the plotted upper curvature after equals cfacs smooth\'s');
    }
    // pasted coordinates
    const text = fs.readFileSync(path.join(AIRFOILS, 'naca63412_lednicer.dat'), 'utf8');
    await page.fill('#paste', text);
    ok = await nextRun(page, () => page.click('#use-paste'), 'pasting coordinates');
    if (ok) {
        const got = await plotted(page, 'geometry');
        const doc = JSON.parse(cliSmooth({ steps: [{ surface: 'upper', epsilon: 0.001,
            segment: [0, 1] }] }, 'naca63412_lednicer.dat', 'json'));
        check(sameSeries(series(got, 'upper after'), pairs(doc.airfoil.upper.map((p) => p[0]),
            doc.airfoil.upper.map((p) => p[1]))), 'pasted NACA 63-412: plotted geometry after equals cfacs\'s');
    }
    // an unreadable paste: the error goes to the airfoil section
    await page.fill('#paste', 'not an airfoil\n1 2 3\n');
    await nextError(page, () => page.click('#use-paste'), 'pasting garbage');
    const msg = await page.textContent('[data-error-for="/airfoil"]');
    check(msg && msg.length > 5, `an unreadable paste shows its error at the airfoil (got "${msg}")`);
    // a bundled example
    await nextRun(page, () => page.selectOption('#example', 'rae2822.dat'), 'choosing an example');
}

async function recipeAndPlots(page) {
    const rae = (recipe) => JSON.parse(cliSmooth(recipe, 'rae2822.dat', 'json'));
    let doc = rae({ steps: [{ surface: 'upper', epsilon: 0.001, segment: [0, 1] }] });
    let got = await plotted(page, 'curvature');
    check(got && got.length === 4, `curvature plot has 4 series (got ${got && got.map((s) => s.label)})`);
    check(sameSeries(series(got, 'upper after'), pairs(doc.curvature.upper.x,
        doc.curvature.upper.analytic_after)), 'upper curvature after equals cfacs smooth\'s');
    const before = series(got, 'upper before');
    check(before && before.y.some((v, i) => v !== series(got, 'upper after').y[i]),
        'the upper curvature changed');
    check(sameSeries(series(got, 'lower after'), pairs(doc.curvature.lower.x,
        doc.curvature.lower.analytic_after)), 'lower curvature after equals cfacs smooth\'s');
    const change = await plotted(page, 'change');
    const up = doc.airfoil.upper;
    const maxChange = Math.max(...series(change, 'upper Δy').y.map(Math.abs));
    check(Math.abs(maxChange - doc.steps[0].max_abs_change) <= 1e-12 + 1e-9 * maxChange &&
        series(change, 'upper Δy').x.length === up.length,
    `the change plot peaks at the step's max change (${maxChange} vs ${doc.steps[0].max_abs_change})`);

    // add a step: lower, epsilon 0.01
    await nextRun(page, () => page.click('#add-step'), 'adding a step');
    let st = await steps(page);
    check(st.length === 2 && st[1].surface === 'lower', `a lower step was added (${JSON.stringify(st)})`);
    doc = rae({ steps: st });
    got = await plotted(page, 'curvature');
    check(sameSeries(series(got, 'lower after'), pairs(doc.curvature.lower.x,
        doc.curvature.lower.analytic_after)), 'two steps: lower curvature after equals cfacs smooth\'s');

    // epsilon of step 1 typed; thickness station on step 2
    const eps = page.locator('#steps > li').nth(0).locator('input[aria-label="epsilon value"]');
    await nextRun(page, () => eps.fill('0.003'), 'typing epsilon');
    const thick = page.locator('#steps > li').nth(1).locator('.field[data-pointer$="/thickness"] input[type="text"]');
    await nextRun(page, async () => {
        await thick.fill('0.3');
        await thick.press('Tab');
    }, 'a thickness station');
    st = await steps(page);
    check(st[0].epsilon === 0.003 && st[1].thickness && st[1].thickness.at[0] === 0.3,
        `the recipe holds the typed values (${JSON.stringify(st)})`);
    doc = rae({ steps: st });
    got = await plotted(page, 'curvature');
    check(sameSeries(series(got, 'upper after'), pairs(doc.curvature.upper.x,
        doc.curvature.upper.analytic_after)), 'epsilon 0.003: upper curvature after equals cfacs smooth\'s');
    const cells = await page.$$eval('#diagnostics tbody tr', (rows) => rows.map((r) =>
        [...r.children].map((c) => c.textContent)));
    check(cells.length === 2 && cells[1].some((c) => c.includes('x=0.3')) &&
        cells[0][3] === doc.steps[0].outcome,
    `diagnostics: two rows, outcome and thickness shown (${JSON.stringify(cells)})`);
    const summary = await page.$$eval('#summary tbody tr', (rows) => rows.length);
    check(summary === 8, `geometry summary has 8 rows (${summary})`);

    // the third-derivative jumps: CFACS keeps every jump within ±|jump
    // before|, which holds for the page's jumps only if they are the
    // core's (the spline in t = x^abar through the result's points)
    for (const surf of ['upper', 'lower']) {
        const j = await plotted(page, `jumps-${surf}`);
        const b = series(j, 'bound +|before|'), a = series(j, 'after'), pre = series(j, 'before');
        const n = doc.airfoil[surf].length;
        if (!check(a && b && pre && a.y.length === n - 4 && b.y.length === n - 4,
            `${surf} jumps: ${n - 4} knots plotted (${a && a.y.length})`))
            continue;
        const max = Math.max(...b.y);
        const over = a.y.filter((v, i) => Math.abs(v) > b.y[i] + 1e-9 * max).length;
        check(over === 0 && max > 0, `${surf} jumps after within their bounds (${over} outside)`);
        check(pre.y.every((v, i) => Math.abs(v) === b.y[i]), `${surf} bounds are |jump before|`);
        const atBound = a.y.filter((v, i) => Math.abs(Math.abs(v) - b.y[i]) <= 1e-9 * max).length;
        check(a.y.some((v, i) => Math.abs(v - pre.y[i]) > 1e-6 * max) && atBound > 0,
            `${surf} jumps changed, ${atBound} of ${a.y.length} at their bound`);
    }

    // the three-point curvature, and the linear axis
    await page.selectOption('#kappa-kind', 'three_point');
    got = await plotted(page, 'curvature');
    check(sameSeries(series(got, 'upper after'), pairs(doc.curvature.upper.x, doc.curvature.upper.after)),
        'three-point curvature after equals cfacs smooth\'s');
    await page.selectOption('#kappa-kind', 'analytic');
    return doc;
}

async function regionsAndDrag(page) {
    await page.click('[data-region="le"]');
    let r = await page.evaluate(() => [window.cfacs.plotRange('curvature'),
        window.cfacs.plotRange('geometry'), window.cfacs.plotRange('change')]);
    check(r.every((x) => x && x[0] === 0 && x[1] === 0.05), `LE region on all linked plots (${JSON.stringify(r)})`);
    await page.click('[data-region="te"]');
    r = await page.evaluate(() => window.cfacs.plotRange('geometry'));
    check(r[0] === 0.8 && r[1] === 1, `TE region (${r})`);
    await page.click('[data-region="full"]');
    // drag 0.2 .. 0.6 on the curvature plot: the segment of the selected step (2)
    await page.check('#drag-segment');
    const box = await page.locator('#plot-curvature .u-over').boundingBox();
    const at = (f) => box.x + f * box.width;
    await nextRun(page, async () => {
        await page.mouse.move(at(0.2), box.y + box.height / 2);
        await page.mouse.down();
        await page.mouse.move(at(0.4), box.y + box.height / 2, { steps: 4 });
        await page.mouse.move(at(0.6), box.y + box.height / 2, { steps: 4 });
        await page.mouse.up();
    }, 'dragging a segment');
    const st = await steps(page);
    const seg = st[1].segment;
    check(Math.abs(seg[0] - 0.2) < 0.01 && Math.abs(seg[1] - 0.6) < 0.01,
        `the drag set step 2's segment to about [0.2, 0.6] (${seg})`);
    const inputs = await page.locator('#steps > li').nth(1).locator('input[data-seg]').evaluateAll(
        (l) => l.map((i) => Number(i.value)));
    check(inputs[0] === seg[0] && inputs[1] === seg[1], `the segment inputs show it (${inputs})`);
    await page.uncheck('#drag-segment');
    const hash = decodeURIComponent(await page.evaluate(() => location.hash));
    check(hash.includes(`"segment":[${seg[0]},${seg[1]}]`), `the URL holds the new segment (${hash})`);
}

async function fieldError(page) {
    const before = await plotted(page, 'curvature');
    const eps = page.locator('#steps > li').nth(0).locator('input[aria-label="epsilon value"]');
    await nextError(page, () => eps.fill('200'), 'epsilon 200');
    const slot = page.locator('[data-pointer="/recipe/steps/0/epsilon"] > .field-error');
    const text = await slot.textContent();
    check(text && text.length > 3, `the epsilon error is at step 1's epsilon field (got "${text}")`);
    check(await eps.getAttribute('aria-invalid') === 'true', 'the epsilon input is marked invalid');
    const other = await page.textContent('[data-pointer="/recipe/steps/1/epsilon"] > .field-error');
    check(!other, `no error at step 2's epsilon (got "${other}")`);
    const after = await plotted(page, 'curvature');
    check(JSON.stringify(after) === JSON.stringify(before), 'the last result stays on screen');
    await nextRun(page, () => eps.fill('0.003'), 'fixing epsilon');
    check(!(await slot.textContent()), 'the error is gone once the field is fixed');
}

async function downloads(page) {
    const st = await steps(page);
    const recipe = { steps: st.map((s) => ({ ...s })) };
    const sel = await downloadText(page, '#dl-selig');
    const want = cliSmooth(recipe, 'rae2822.dat', 'selig');
    check(sel.bytes.equals(want), `Selig download (${sel.name}, ${sel.bytes.length} bytes) equals ` +
        `cfacs smooth --format selig (${want.length} bytes) byte for byte`);
    const led = await downloadText(page, '#dl-lednicer');
    const wantL = cliSmooth(recipe, 'rae2822.dat', 'lednicer');
    check(led.bytes.equals(wantL), `Lednicer download (${led.bytes.length} bytes) equals cfacs smooth ` +
        `--format lednicer (${wantL.length} bytes) byte for byte`);
    const js = await downloadText(page, '#dl-json');
    const wantJ = JSON.parse(cliSmooth(recipe, 'rae2822.dat', 'json'));
    check(masked(JSON.parse(js.bytes.toString())) === masked(wantJ),
        'JSON download equals cfacs smooth\'s document (elapsed_ms masked)');
    const rep = await downloadText(page, '#dl-report');
    const text = rep.bytes.toString();
    check(text.includes('RAE 2822') && text.includes('| 1 | lower |') &&
        text.includes(String(wantJ.steps[1].epsilon_target)), 'the report names the airfoil and both steps');
}

async function urlReload(ctx, page) {
    const url = page.url();
    const again = await ctx.newPage();
    await again.goto(url);
    await waitFor(again, () => window.cfacs && window.cfacs.runs > 0, null, 'the reloaded view');
    check(JSON.stringify(await steps(again)) === JSON.stringify(await steps(page)),
        'the reloaded URL restores the recipe');
    check(JSON.stringify(await plotted(again, 'curvature')) ===
        JSON.stringify(await plotted(page, 'curvature')), 'and the same plotted curvature');
    const file = await shot(again, 'dashboard-smoothing.png');
    await again.close();
    return file;
}

async function retry(page) {
    let calls = 0;
    await page.route('**/v1/smooth', async (route) => {
        calls++;
        if (calls === 1)
            await route.fulfill({ status: 503, headers: { 'Retry-After': '1',
                'Content-Type': 'application/problem+json' },
            body: JSON.stringify({ type: 'urn:cfacs:problem:overloaded', title: 'Overloaded',
                status: 503, detail: 'queue full (injected by the test)' }) });
        else
            await route.continue();
    });
    const t0 = Date.now();
    let waitSeen = false;
    await nextRun(page, async () => {
        await page.click('#run');
        waitSeen = await waitFor(page, () => /trying again in 1 s/.test(
            document.querySelector('#status').textContent), null, 'the waiting notice');
    }, 'a run answered 503 first');
    const waited = Date.now() - t0;
    const status = await page.textContent('#status');
    check(calls === 2 && waited >= 900, `a 503 with Retry-After: 1 is retried once after ~1 s ` +
        `(${calls} calls, ${waited} ms)`);
    check(waitSeen, 'the page said it waits while it waited');
    check(/answered after 1 polite retry/.test(status), `and that the retry was answered (${status})`);
    await page.unroute('**/v1/smooth');
}

async function a11y(page) {
    const unlabeled = await page.evaluate(() => [...document.querySelectorAll('input, select, textarea')]
        .filter((e) => e.type !== 'hidden' && !(e.labels && e.labels.length) &&
            !e.getAttribute('aria-label') && !e.getAttribute('aria-labelledby'))
        .map((e) => e.outerHTML.slice(0, 80)));
    check(unlabeled.length === 0, `every control has a label (${unlabeled.join(' ')})`);
    await page.focus('#tab-smooth');
    await page.keyboard.press('ArrowRight');
    const sel = await page.evaluate(() => [document.activeElement.id,
        document.querySelector('#tab-compare').getAttribute('aria-selected'),
        document.querySelector('#view-compare').hidden, document.querySelector('#view-smooth').hidden]);
    check(sel[0] === 'tab-compare' && sel[1] === 'true' && !sel[2] && sel[3],
        `ArrowRight moves to the Compare tab (${sel})`);
    await page.keyboard.press('ArrowLeft');
    check(await page.evaluate(() => document.activeElement.id) === 'tab-smooth', 'ArrowLeft back');
}

async function compareView(page) {
    await page.click('#tab-compare');
    const st = await steps(page);
    const step = st[1];
    const before = await page.evaluate(() => window.cfacs.compares);
    await page.click('#compare-run');
    if (!(await waitFor(page, (n) => window.cfacs.compares > n, before, 'the comparison')))
        return;
    const cstep = { surface: step.surface, epsilon: step.epsilon, segment: step.segment,
        thickness: { at: step.thickness.at } };
    const want = JSON.parse(cli(['compare', '--step', JSON.stringify(cstep), path.join(AIRFOILS,
        'rae2822.dat')]));
    const got = await plotted(page, 'compare');
    check(got && got.length === 4, `compare plot: before and 3 methods (${got && got.map((s) => s.label)})`);
    for (const m of want.methods)
        check(sameSeries(series(got, m.method), pairs(want.airfoil.x, m.curvature)),
            `compare: ${m.method}'s plotted curvature equals cfacs compare's`);
    const rows = await page.$$eval('#compare-table tbody tr', (r) => r.map((tr) =>
        tr.firstElementChild.textContent));
    check(JSON.stringify(rows) === JSON.stringify(want.methods.map((m) => m.method)),
        `compare table: one row per method (${rows})`);
    await shot(page, 'dashboard-compare.png');
    // a field error of the step lands at the recipe's field
    const eps = page.locator('#steps > li').nth(1).locator('input[aria-label="epsilon value"]');
    await page.uncheck('#auto-run');
    await eps.fill('-1');
    await nextError(page, () => page.click('#compare-run'), 'compare with epsilon -1');
    const text = await page.textContent('[data-pointer="/recipe/steps/1/epsilon"] > .field-error');
    check(text && text.length > 3, `compare's /step/epsilon error is at step 2's epsilon (got "${text}")`);
    await eps.fill(String(step.epsilon));
    await page.check('#auto-run');
}

async function study(page, A) {
    await page.click('#tab-study');
    await page.fill('#study-eps', '0.001, 0.01');
    await page.fill('#study-seg', '0 1; 0.1 0.9');
    await page.click('#study-run');
    if (!(await waitFor(page, () => window.cfacs.study.job &&
        ['succeeded', 'failed', 'cancelled'].includes(window.cfacs.study.job.state) &&
        window.cfacs.study.rows.every((r) => r.state !== 'queued' && r.state !== 'running'),
    null, 'the trade study to end')))
        return;
    const job = await page.evaluate(() => window.cfacs.study.job);
    check(job.state === 'succeeded' && job.progress.total === 4 && job.progress.done === 4,
        `the study succeeded with 4 variants (${JSON.stringify(job.progress)})`);
    const prog = await page.evaluate(() => [document.querySelector('#study-progress').value,
        document.querySelector('#study-progress').max]);
    check(prog[0] === 4 && prog[1] === 4, `progress bar full (${prog})`);
    const result = await (await fetch(`${A.origin}/v1/jobs/${job.id}/result`)).json();
    const colValues = () => page.$$eval('#variants tbody td[data-key="max_change"]',
        (l) => l.map((td) => Number(td.dataset.value)));
    await page.click('#variants button.sort[data-key="max_change"]');
    let v = await colValues();
    const sortedUp = result.rows.map((r) => r.max_change).sort((a, b) => a - b);
    check(JSON.stringify(v) === JSON.stringify(sortedUp), `sorted by max change, ascending (${v})`);
    await page.click('#variants button.sort[data-key="max_change"]');
    v = await colValues();
    check(JSON.stringify(v) === JSON.stringify([...sortedUp].reverse()), `then descending (${v})`);
    const sortState = await page.getAttribute('#variants th:has(button[data-key="max_change"])', 'aria-sort');
    check(sortState === 'descending', `aria-sort says so (${sortState})`);
    const scatter = await plotted(page, 'scatter');
    check(scatter && scatter[0].x.length === 4, 'the scatter has 4 points');
    // overlay: click the first row
    const first = await page.getAttribute('#variants tbody tr:first-child', 'data-variant');
    await page.click('#variants tbody tr:first-child');
    await waitFor(page, (k) => (window.cfacs.plotSeries('variants') || [])
        .some((s) => s.label === `variant ${k}`), first, 'the overlaid variant');
    const doc = await (await fetch(`${A.origin}/v1/jobs/${job.id}/variants/${first}`)).json();
    const surf = (await steps(page))[1].surface;
    check(sameSeries(series(await plotted(page, 'variants'), `variant ${first}`),
        pairs(doc.curvature[surf].x, doc.curvature[surf].analytic_after)),
    `the overlaid variant ${first} plots its document's curvature`);
    await shot(page, 'dashboard-study.png');

    // the URL names the study: a new page shows it again
    const shared = await page.context().newPage();
    await shared.goto(page.url());
    await waitFor(shared, () => window.cfacs && window.cfacs.study.job &&
        window.cfacs.study.job.state === 'succeeded' &&
        document.querySelectorAll('#variants tbody tr').length === 4, null, 'the shared study');
    check(await shared.evaluate(() => window.cfacs.study.job.id) === job.id &&
        await shared.getAttribute('#tab-study', 'aria-selected') === 'true',
    'the URL reopens the trade study in its tab');
    await shared.close();

    // a large study (the API's most variants), cancelled at once
    const epsList = Array.from({ length: 250 }, (_, k) => (0.0005 * (1 + k / 25)).toPrecision(3));
    await page.fill('#study-eps', epsList.join(', '));
    await page.fill('#study-seg', '0 1; 0.05 0.95; 0.1 0.9; 0.2 0.8');
    await page.click('#study-run');
    await waitFor(page, (id) => window.cfacs.study.job && window.cfacs.study.job.id !== id, job.id,
        'the second study');
    await page.click('#study-cancel');
    await waitFor(page, () => window.cfacs.study.job &&
        ['succeeded', 'failed', 'cancelled'].includes(window.cfacs.study.job.state), null,
    'the cancelled study');
    const j2 = await page.evaluate(() => window.cfacs.study.job);
    check(j2.state === 'cancelled' && j2.progress.total === 1000 && j2.progress.succeeded < 1000,
        `the 1000-variant study was cancelled (${j2.state}, ${JSON.stringify(j2.progress)})`);
}

// Presets, reordering, removing, the slider by keyboard, a dropped file.
async function recipeEditing(page) {
    const rae = (recipe) => JSON.parse(cliSmooth(recipe, 'rae2822.dat', 'json'));
    const same = async (st, what) => {
        const doc = rae({ steps: st });
        const got = await plotted(page, 'curvature');
        check(['upper', 'lower'].every((s) => sameSeries(series(got, `${s} after`),
            pairs(doc.curvature[s].x, doc.curvature[s].analytic_after))),
        `${what}: plotted curvature after equals cfacs smooth's`);
    };
    await page.selectOption('#preset', 'cleanup');
    await nextRun(page, () => page.click('#apply-preset'), 'the cleanup preset');
    let st = await steps(page);
    const presets = await (await fetch(new URL('/v1/presets', page.url()))).json();
    check(JSON.stringify(st) === JSON.stringify(presets.presets[0].steps),
        `the preset's steps are the recipe (${JSON.stringify(st)})`);
    const doc = JSON.parse(cli(['smooth', '--preset', 'cleanup', path.join(AIRFOILS, 'rae2822.dat')]));
    const got = await plotted(page, 'curvature');
    check(sameSeries(series(got, 'upper after'), pairs(doc.curvature.upper.x,
        doc.curvature.upper.analytic_after)), 'cleanup: equals cfacs smooth --preset cleanup');
    await nextRun(page, () => page.click('button[aria-label="Move step 3 up"]'), 'moving step 3 up');
    st = await steps(page);
    check(st.map((x) => x.surface).join() === 'upper,le,lower', `step 3 moved up (${st.map((x) => x.surface)})`);
    await same(st, 'reordered');
    await nextRun(page, () => page.click('button[aria-label="Remove step 2"]'), 'removing step 2');
    st = await steps(page);
    check(st.map((x) => x.surface).join() === 'upper,lower', `step 2 removed (${st.map((x) => x.surface)})`);
    await same(st, 'removed');
    const slider = page.locator('#steps > li').nth(0).locator('input[type="range"]');
    await nextRun(page, async () => {
        await slider.focus();
        await page.keyboard.press('ArrowRight');
        await page.keyboard.press('ArrowRight');
    }, 'the slider moved by keyboard');
    st = await steps(page);
    check(st[0].epsilon === Number(Math.pow(10, -3 + 0.1).toPrecision(3)),
        `two slider steps: epsilon 10^-2.9 (${st[0].epsilon})`);
    await same(st, 'slider');
    const text = fs.readFileSync(path.join(AIRFOILS, 'n0012.dat'), 'utf8');
    await nextRun(page, () => page.evaluate((t) => {
        const dt = new DataTransfer();
        dt.items.add(new File([t], 'n0012.dat', { type: 'text/plain' }));
        document.querySelector('main').dispatchEvent(new DragEvent('drop', { dataTransfer: dt,
            bubbles: true, cancelable: true }));
    }, text), 'dropping a file');
    const name = await page.textContent('#airfoil-name');
    check(/NACA 0012/i.test(name), `the dropped file is loaded (${name})`);
}

async function cors(ctx, A, B, C) {
    const page = await ctx.newPage();
    await page.goto(`${A.origin}/?api=${encodeURIComponent(B.origin)}#example=rae2822.dat`);
    if (await waitFor(page, () => window.cfacs && window.cfacs.runs > 0, null, 'a result via the other origin'))
        check((await page.textContent('#status')).includes(B.origin), 'the page talks to the other daemon');
    await page.close();
    const refused = await ctx.newPage();
    await refused.goto(`${A.origin}/?api=${encodeURIComponent(C.origin)}#example=rae2822.dat`);
    await waitFor(refused, () => /does not answer/.test(document.querySelector('#status').textContent),
        null, 'the refusal without --cors-origins');
    check(await refused.evaluate(() => window.cfacs.runs) === 0,
        'a daemon without --cors-origins is not usable from another origin');
    await refused.close();
}

// A daemon started with --tokens: the page's requests get 401 until a
// token is typed in; then it works, and the token is in sessionStorage,
// never in the URL.
async function auth(ctx, D) {
    const page = await ctx.newPage();
    await page.goto(`${D.origin}/#example=rae2822.dat`);
    const slot = '[data-error-for="/airfoil"]';
    await waitFor(page, (s) => /access token/.test(document.querySelector(s).textContent),
        slot, 'the 401 hint without a token');
    check(await page.evaluate(() => window.cfacs.runs) === 0, 'no result without a token');
    await page.fill('#token', D.token);
    await Promise.all([page.waitForNavigation(), page.click('#use-token')]);
    if (await waitFor(page, () => window.cfacs && window.cfacs.runs > 0, null,
        'a result with the token'))
        check(true, 'the token opens the daemon');
    check(!page.url().includes(D.token), 'the token is not in the URL');
    check(await page.evaluate(() => sessionStorage.getItem('cfacs-token')) === D.token,
        'the token is kept in sessionStorage');
    await page.close();
}

// A daemon with a tokens file of one principal holding the smooth scope.
async function startAuthDaemon() {
    const r = spawnSync(path.join(BUILD, 'cfacsd'), ['token', 'new', 'dash', '--scopes', 'smooth']);
    const out = String(r.stdout);
    const token = (out.match(/^token: (\S+)/m) || [])[1];
    const line = (out.match(/^line: +(.+)$/m) || [])[1];
    const file = path.join(fs.mkdtempSync(path.join(tmp, 'tokens-')), 'tokens');
    fs.writeFileSync(file, line + '\n');
    const d = await startDaemon('d', ['--workers', '1', '--tokens', file]);
    return { ...d, token };
}

async function main() {
    if (!fs.existsSync(CHROMIUM)) {
        check(false, `no Chromium at ${CHROMIUM} (scripts/deps.sh test installs Debian's chromium)`);
        return;
    }
    const A = await startDaemon('a', ['--workers', '2', '--job-workers', '1']);
    const B = await startDaemon('b', ['--workers', '1', '--cors-origins', A.origin]);
    const C = await startDaemon('c', ['--workers', '1']);
    const D = await startAuthDaemon();
    const browser = await chromium.launch({ executablePath: CHROMIUM, headless: true,
        args: ['--no-sandbox', '--disable-gpu', '--disable-dev-shm-usage'] });
    try {
        const ctx = await browser.newContext({ viewport: { width: 1400, height: 1000 },
            acceptDownloads: true });
        const foreign = [];
        const allowed = [A.origin, B.origin, C.origin, D.origin];
        ctx.on('request', (r) => {
            const u = new URL(r.url());
            if (!['blob:', 'data:'].includes(u.protocol) && !allowed.includes(u.origin))
                foreign.push(r.url());
        });
        const pageErrors = [];
        ctx.on('page', (p) => p.on('pageerror', (e) => pageErrors.push(e.message)));
        await firstPaint(ctx, A);
        const page = await ctx.newPage();
        await loading(page, A);
        await recipeAndPlots(page);
        await regionsAndDrag(page);
        await fieldError(page);
        await downloads(page);
        const main = await urlReload(ctx, page);
        await retry(page);
        if (UPDATE_DOCS) {
            fs.mkdirSync(path.join(ROOT, 'docs', 'img'), { recursive: true });
            fs.copyFileSync(main, path.join(ROOT, 'docs', 'img', 'dashboard.png'));
        }
        await a11y(page);
        await compareView(page);
        await study(page, A);
        await recipeEditing(page);
        await cors(ctx, A, B, C);
        await auth(ctx, D);
        check(foreign.length === 0, `the page asked only its daemons (${foreign.slice(0, 3)})`);
        check(pageErrors.length === 0, `no script error on the page (${pageErrors.slice(0, 3)})`);
    } finally {
        await browser.close();
    }
}

let rc = 0;
try {
    await main();
} catch (e) {
    check(false, `stopped: ${e.stack || e.message}`);
}
for (const { child: d, log } of daemons) {
    if (d.exitCode === null) {
        d.kill('SIGTERM');
        await new Promise((r) => {
            const t = setTimeout(() => { d.kill('SIGKILL'); r(); }, 10000);
            d.on('exit', () => { clearTimeout(t); r(); });
        });
    }
    check(d.exitCode === 0, `a daemon ended with status ${d.exitCode} (signal ${d.signalCode}) ` +
        `on SIGTERM`);
    const text = fs.existsSync(log) ? fs.readFileSync(log, 'utf8') : '';
    const report = /(AddressSanitizer|LeakSanitizer|runtime error)/.exec(text);
    check(!report, `a daemon's log has a sanitizer report: ${report && text.slice(report.index,
        report.index + 300)}`);
}
fs.rmSync(tmp, { recursive: true, force: true });
console.log(`web-e2e: screenshots in ${path.relative(ROOT, ARTIFACTS) || '.'}`);
console.log(`web-e2e: ${passed} passed, ${failed} failed`);
rc = failed ? 1 : 0;
process.exit(rc);
