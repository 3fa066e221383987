// screenshot.mjs: the picture of the playground in docs/img/playground.png.
//
//   node web/tools/screenshot.mjs GFXLAB SITE-DIR OUT.png [EXAMPLE.gfx]
//
// Headless Chromium (Debian's, $GFX_CHROMIUM or /usr/bin/chromium) opens
// the site, picks the example (lab04_solids.gfx), runs it and takes the
// page at 1280x720; gfxlab itself then makes it small (a 256-colour
// palette PNG).
import {chromium} from 'playwright-core';
import {serve} from './serve.mjs';
import {spawnSync} from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';

const [gfxlab, site, outArg, example = 'lab04_solids.gfx'] = process.argv.slice(2);
if (!gfxlab || !site || !outArg) {
    console.error('usage: node web/tools/screenshot.mjs GFXLAB SITE-DIR OUT.png [EXAMPLE.gfx]');
    process.exit(64);
}
const out = path.resolve(outArg);
const tmp = fs.mkdtempSync(path.join(os.tmpdir(), 'gfxlab-shot-'));
const {server, port} = await serve({root: path.resolve(site), port: 0, log: false});
const browser = await chromium.launch({
    executablePath: process.env.GFX_CHROMIUM || '/usr/bin/chromium',
    args: ['--headless', '--no-sandbox', '--disable-gpu', '--no-first-run',
           '--disable-background-networking', '--disable-component-update'],
});
try {
    const page = await browser.newPage({viewport: {width: 1280, height: 720}});
    await page.goto(`http://127.0.0.1:${port}/`);
    await page.waitForSelector('body[data-ready=true]', {timeout: 120000});
    await page.selectOption('#examples', example);
    await page.waitForFunction((f) => document.getElementById('file-name').textContent === f, example);
    await page.fill('#ref-search', 'cube');
    await page.click('#run');
    await page.waitForFunction(() => Number(document.getElementById('status').dataset.runs || 0) > 0,
                               null, {timeout: 120000});
    await page.mouse.move(0, 0);
    await page.screenshot({path: path.join(tmp, 'shot.png')});
} finally {
    await browser.close();
    server.close();
}
const script = path.join(tmp, 'small.gfx');
fs.writeFileSync(script, `let s = load(${JSON.stringify(path.join(tmp, 'shot.png'))})\n` +
                 'canvas(s.width, s.height)\nimage(s)\nsave("small.png", colors: 256)\n');
const r = spawnSync(path.resolve(gfxlab), ['-q', '-o', tmp, script], {encoding: 'utf8'});
if (r.status !== 0) {
    console.error(r.stderr);
    process.exit(1);
}
fs.copyFileSync(path.join(tmp, 'small.png'), out);
fs.rmSync(tmp, {recursive: true, force: true});
console.log(`${out}: ${fs.statSync(out).size} bytes`);
