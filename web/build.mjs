#!/usr/bin/env node
// build.mjs - builds the dashboard into web/dist (index.html, app.js,
// app.css) with esbuild: src/main.js and what it imports (uPlot from
// node_modules, the example airfoils as text) bundled and minified,
// without source maps or build paths, so that the same sources and the
// same pinned packages give the same bytes. web/dist is committed (see
// README.md); --check builds into a temporary folder instead and exits 1
// when that differs from web/dist (the test `make test` runs).
import { build } from 'esbuild';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const here = path.dirname(fileURLToPath(import.meta.url));
const check = process.argv.includes('--check');
const dist = path.join(here, 'dist');
const out = check ? fs.mkdtempSync(path.join(os.tmpdir(), 'cfacs-web-')) : dist;

async function main() {
    fs.mkdirSync(out, { recursive: true });
    await build({
        entryPoints: [path.join(here, 'src', 'main.js')],
        bundle: true,
        minify: true,
        format: 'iife',
        target: ['chrome100', 'firefox100', 'safari15'],
        outfile: path.join(out, 'app.js'),
        loader: { '.dat': 'text' },
        legalComments: 'eof',
        charset: 'utf8',
        logLevel: 'warning',
        absWorkingDir: here,
    });
    fs.copyFileSync(path.join(here, 'src', 'index.html'), path.join(out, 'index.html'));
    if (!check) {
        console.log(`web: built ${fs.readdirSync(out).sort().join(', ')} in web/dist`);
        return 0;
    }
    const names = (d) => fs.readdirSync(d).sort();
    const a = names(dist), b = names(out);
    let same = a.join() === b.join();
    for (const n of b)
        if (same && !fs.readFileSync(path.join(dist, n)).equals(fs.readFileSync(path.join(out, n)))) {
            console.log(`web: web/dist/${n} differs from a fresh build (run: make web)`);
            same = false;
        }
    if (a.join() !== b.join())
        console.log(`web: web/dist holds ${a.join(', ')}; a fresh build ${b.join(', ')}`);
    fs.rmSync(out, { recursive: true, force: true });
    console.log(same ? 'web: web/dist equals a fresh build' : 'web: web/dist is stale');
    return same ? 0 : 1;
}

main().then((rc) => process.exit(rc), (e) => {
    console.error(`web: build failed: ${e.message}`);
    process.exit(2);
});
