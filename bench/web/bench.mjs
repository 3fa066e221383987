// The playground against the native CLI, on the same machine: every example
// run both ways, alternating (native, browser, native, browser, ...), and
// for each example the median of the per-pair ratios browser / native.
//
//   node bench/web/bench.mjs GFXLAB SITE-DIR [PAIRS] [EXAMPLE.gfx ...]
//
// Native: the wall time of `gfxlab -q -o DIR EXAMPLE` as a process, from
// examples/. Browser: the time from the Run click to the picture on the
// page (the run in the worker, decoding the files it wrote, drawing), in
// headless Chromium, with the page loaded once and the example picked from
// the menu. One warm-up run of each side comes first and is not counted.
// First it prints what the page fetched until it was ready (bytes as sent,
// headers included, gzip where the browser accepts it).
import {chromium} from '../../web/node_modules/playwright-core/index.mjs';
import {serve} from '../../web/tools/serve.mjs';
import {spawnSync} from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import {fileURLToPath} from 'node:url';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
const [gfxlab, site, pairsArg, ...only] = process.argv.slice(2);
if (!gfxlab || !site) {
    console.error('usage: node bench/web/bench.mjs GFXLAB SITE-DIR [PAIRS] [EXAMPLE.gfx ...]');
    process.exit(64);
}
const PAIRS = Number(pairsArg || 5);
const examplesDir = path.join(root, 'examples');
const examples = only.length ? only
    : fs.readdirSync(examplesDir).filter((f) => f.endsWith('.gfx')).sort();
const out = fs.mkdtempSync(path.join(os.tmpdir(), 'gfxlab-bench-'));

const median = (xs) => {
    const s = [...xs].sort((a, b) => a - b), m = s.length >> 1;
    return s.length % 2 ? s[m] : (s[m - 1] + s[m]) / 2;
};

function native(file) {
    const t0 = process.hrtime.bigint();
    const r = spawnSync(path.resolve(gfxlab), ['-q', '-o', out, file], {cwd: examplesDir});
    const ms = Number(process.hrtime.bigint() - t0) / 1e6;
    if (r.status !== 0) {
        throw new Error(`${file}: gfxlab exited ${r.status}: ${r.stderr}`);
    }
    return ms;
}

async function browserRun(page) {
    const runs = Number(await page.getAttribute('#status', 'data-runs') || 0);
    await page.click('#run');
    await page.waitForFunction((n) => Number(document.getElementById('status').dataset.runs || 0) > n,
                               runs, {timeout: 600000});
    const st = await page.getAttribute('#status', 'data-state');
    if (st !== 'ok') {
        throw new Error(`browser: ${await page.textContent('#status')}`);
    }
    return {total: Number(await page.getAttribute('#status', 'data-total-ms')),
            run: Number(await page.getAttribute('#status', 'data-run-ms')),
            read: Number(await page.getAttribute('#status', 'data-read-ms'))};
}

const {server, port} = await serve({root: site, port: 0, log: false});
const browser = await chromium.launch({
    executablePath: process.env.GFX_CHROMIUM || '/usr/bin/chromium',
    args: ['--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
           '--disable-background-networking', '--disable-component-update', '--disable-sync'],
});
try {
    const page = await browser.newPage({viewport: {width: 1400, height: 900}});
    // what the page fetches until it is ready, as sent (gzip where accepted)
    const fetched = [];
    page.on('requestfinished', (r) => fetched.push(r.sizes().then((z) =>
        [r.url(), z.responseBodySize + z.responseHeadersSize])));
    await page.goto(`http://127.0.0.1:${port}/`);
    await page.waitForSelector('body[data-ready=true]', {timeout: 120000});
    const sizes = await Promise.all(fetched);
    const bytes = sizes.reduce((a, [, n]) => a + n, 0);
    console.log(`page load: ${sizes.length} requests, ${(bytes / 1024).toFixed(0)} KiB ` +
                `(${(bytes / 1e6).toFixed(2)} MB) transferred until the page is ready`);
    console.log(`playground vs native gfxlab, ${PAIRS} alternating pairs per example ` +
                `(median of browser/native per pair)`);
    console.log('example                      native ms  browser ms  (run  files)   ratio');
    const ratios = [];
    for (const file of examples) {
        await page.selectOption('#examples', file);
        await page.waitForFunction((f) => document.getElementById('file-name').textContent === f,
                                   file);
        native(file);
        await browserRun(page);
        const n = [], b = [], w = [], f = [], r = [];
        for (let i = 0; i < PAIRS; i++) {
            n.push(native(file));
            const t = await browserRun(page);
            b.push(t.total);
            w.push(t.run);
            f.push(t.read);
            r.push(b[i] / n[i]);
        }
        ratios.push(median(r));
        console.log(`${file.padEnd(28)} ${median(n).toFixed(0).padStart(9)} ` +
                    `${median(b).toFixed(0).padStart(11)} ${median(w).toFixed(0).padStart(6)} ` +
                    `${median(f).toFixed(0).padStart(6)} ` +
                    `${median(r).toFixed(2).padStart(7)}`);
    }
    const geo = Math.exp(ratios.reduce((a, x) => a + Math.log(x), 0) / ratios.length);
    console.log(`median ratio ${median(ratios).toFixed(2)}, geometric mean ${geo.toFixed(2)}, ` +
                `worst ${Math.max(...ratios).toFixed(2)}`);
} finally {
    await browser.close();
    server.close();
    fs.rmSync(out, {recursive: true, force: true});
}
