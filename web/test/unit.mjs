#!/usr/bin/env node
// unit.mjs - tests of the page's own numerics, without a browser:
//   - format.js shortest() against the daemon's number formatter: every
//     number token of `cfacs smooth` documents (api/numfmt.c wrote them)
//     of every shipped airfoil must come back as the same text from
//     shortest(Number(token)), and a few hand-picked edge cases;
//   - jumps.js: a cubic in t has no third-derivative jumps, a spline with
//     one kink has exactly that jump at that knot, and the normalized
//     frame transform inverts a known rotation.
// Usage: node web/test/unit.mjs [--build DIR]. Ends with
// "web-unit: N passed, N failed"; exit 1 on any failure.
import { spawnSync } from 'node:child_process';
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { shortest } from '../src/format.js';
import { normalized, thirdDerivativeJumps } from '../src/jumps.js';

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..', '..');
const i = process.argv.indexOf('--build');
const BUILD = path.resolve(ROOT, i > 0 ? process.argv[i + 1] : 'build');
let passed = 0;
let failed = 0;
function check(ok, what) {
    if (ok)
        passed++;
    else {
        failed++;
        console.log(`FAIL web-unit: ${what}`);
    }
}

// shortest() on the numbers the daemon's formatter wrote
const dir = path.join(ROOT, 'tests', 'data', 'airfoils');
let tokens = 0, exps = 0, wrong = 0, example = '';
for (const f of fs.readdirSync(dir).filter((n) => n.endsWith('.dat')).sort()) {
    const r = spawnSync(path.join(BUILD, 'cfacs'), ['smooth', '--preset', 'cleanup',
        path.join(dir, f)], { maxBuffer: 64 << 20 });
    if (r.status !== 0 && r.status !== 1)
        continue; // a file the preset cannot smooth: no document
    const text = r.stdout.toString().replace(/"(?:[^"\\]|\\.)*"/g, '""');
    for (const tok of text.match(/-?\d+(?:\.\d+)?(?:[eE][+-]?\d+)?/g) || []) {
        tokens++;
        exps += /e/i.test(tok) ? 1 : 0;
        const got = shortest(Number(tok));
        if (got !== tok) {
            wrong++;
            example = example || `${f}: ${tok} -> ${got}`;
        }
    }
}
check(tokens > 10000 && exps > 100 && wrong === 0, `shortest() writes ${wrong} of ${tokens} ` +
    `numbers of cfacs documents (${exps} with exponents) otherwise (first: ${example})`);
for (const [v, want] of [[0, '0'], [-0, '-0'], [1e-5, '0.00001'], [9.99e-6, '9.99e-06'],
    [1e16, '1e+16'], [123.5, '123.5'], [-2.5e-7, '-2.5e-07'], [1e300, '1e+300'],
    [5e-324, '5e-324'], [9007199254740992, '9007199254740992'], [0.1, '0.1']])
    check(shortest(v) === want, `shortest(${v}) = ${shortest(v)}, want ${want}`);

// jumps of a cubic in t = x^0.5: zero (to rounding)
const cubic = Array.from({ length: 30 }, (_, k) => {
    const t = k / 29;
    return [t * t, 0.3 + 2 * t - t * t + 0.5 * t * t * t];
});
const jc = thirdDerivativeJumps(cubic, 0.5);
check(jc && jc.j.length === 26 && Math.max(...jc.j.map(Math.abs)) < 1e-8,
    `a cubic has no jumps (${jc && Math.max(...jc.j.map(Math.abs))})`);
// (t - 0.5)^3 for t > 0.5: third derivative 0 then 6, one jump of 6 at t = 0.5
const kink = Array.from({ length: 21 }, (_, k) => [k / 20, Math.max(k / 20 - 0.5, 0) ** 3]);
const jk = thirdDerivativeJumps(kink, 1);
const at = jk ? jk.x.indexOf(0.5) : -1;
check(at >= 0 && Math.abs(jk.j[at] - 6) < 1e-9 &&
    jk.j.every((v, k) => k === at || Math.abs(v) < 1e-9), 'one kink: one jump of 6 at x = 0.5');
check(thirdDerivativeJumps(kink.slice(0, 3), 1) === null, 'fewer than 4 points: no spline');
// the normalized frame: a section rotated by 0.1 rad and scaled comes back
const tr = { dx: -1, dy: -2, rotation_rad: 0.1, scale: 0.5 };
const back = normalized([[1 + 2 * Math.cos(-0.1), 2 + 2 * Math.sin(-0.1)]], tr)[0];
check(Math.abs(back[0] - 1) < 1e-12 && Math.abs(back[1]) < 1e-12,
    `normalized() undoes a rotation and scale (${back})`);

console.log(`web-unit: ${passed} passed, ${failed} failed`);
process.exit(failed ? 1 : 0);
