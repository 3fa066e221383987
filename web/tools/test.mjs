// test.mjs: the playground in headless Chromium, against the native CLI.
//
//   node web/tools/test.mjs GFXLAB SITE-DIR [EXAMPLE.gfx ...]
//
// GFXLAB is the native gfxlab, SITE-DIR the built site (web/tools/build.sh).
// The page is served by serve.mjs on a free loopback port and driven with
// playwright-core in Debian's chromium ($GFX_CHROMIUM, else
// /usr/bin/chromium). Every check compares the page with what the CLI does
// with the same script:
//   - a script typed into the editor, run with Ctrl+Enter: the canvas holds
//     exactly the pixels of the CLI's PNG;
//   - every example (or those named): each PNG it writes, shown on the
//     canvas, equals the CLI's PNG pixel for pixel; each GIF, downloaded,
//     equals the CLI's GIF byte for byte;
//   - an error: listed with line:col, its line marked in the editor, and the
//     same text on standard error as the CLI's;
//   - an endless loop: Stop ends it, and the next run works;
//   - a 10-frame animation: played at its delays (frame k on the canvas is
//     the CLI's --frame k), downloaded as a GIF identical to the CLI's;
//   - a JPEG photo picked with the Photo button, loaded and blurred: the
//     CLI's pixels.
// Canvas pixels are compared exactly where alpha is 255; a canvas stores
// premultiplied colour, so where alpha is below 255 a channel may differ by
// the rounding of that (at most 255/alpha).
// Exit status 0 when every check passed, 1 otherwise.
import {chromium} from 'playwright-core';
import {PNG} from 'pngjs';
import {serve} from './serve.mjs';
import {spawnSync} from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import {fileURLToPath} from 'node:url';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
const [gfxlabArg, siteArg, ...only] = process.argv.slice(2);
if (!gfxlabArg || !siteArg) {
    console.error('usage: node web/tools/test.mjs GFXLAB SITE-DIR [EXAMPLE.gfx ...]');
    process.exit(64);
}
const gfxlab = path.resolve(gfxlabArg);
const site = path.resolve(siteArg);
const scratch = fs.mkdtempSync(path.join(os.tmpdir(), 'gfxlab-playground-'));
let fails = 0, passes = 0;

function check(ok, what, detail = '') {
    if (ok) {
        passes++;
        console.log(`ok: ${what}`);
    } else {
        fails++;
        console.log(`FAIL: ${what}${detail ? `\n  ${detail.replace(/\n/g, '\n  ')}` : ''}`);
    }
    return ok;
}

// {====== The CLI ======}

// Run the native gfxlab on a script in a fresh folder (with extra files
// copied in): {rc, stdout, stderr, dir, out}.
function cli(name, source, {args = [], files = {}, cwd = null} = {}) {
    const dir = cwd || fs.mkdtempSync(path.join(scratch, 'cli-'));
    const out = path.join(dir, 'out');
    fs.rmSync(out, {recursive: true, force: true});
    if (source !== null) {
        fs.writeFileSync(path.join(dir, name), source);
    }
    for (const [n, from] of Object.entries(files)) {
        fs.copyFileSync(from, path.join(dir, n));
    }
    const r = spawnSync(gfxlab, ['-o', 'out', ...args, name], {cwd: dir, encoding: 'utf8'});
    return {rc: r.status, stdout: r.stdout, stderr: r.stderr, dir, out};
}

function readPng(file) {
    const p = PNG.sync.read(fs.readFileSync(file));
    return {w: p.width, h: p.height, rgba: new Uint8Array(p.data)};
}

// The frames in a GIF: its image descriptors, found by walking its blocks.
function gifFrames(b) {
    if (b.length < 13 || b.toString('latin1', 0, 6) !== 'GIF89a' && b.toString('latin1', 0, 6) !== 'GIF87a') {
        return -1;
    }
    let i = 13 + (b[10] & 0x80 ? 3 << ((b[10] & 7) + 1) : 0), n = 0;
    const subBlocks = () => {
        while (i < b.length && b[i] !== 0) {
            i += b[i] + 1;
        }
        i++;
    };
    while (i < b.length) {
        if (b[i] === 0x3b) {
            return n;
        } else if (b[i] === 0x21) {
            i += 2;
            subBlocks();
        } else if (b[i] === 0x2c) {
            n++;
            const flags = b[i + 9];
            i += 10 + (flags & 0x80 ? 3 << ((flags & 7) + 1) : 0) + 1;
            subBlocks();
        } else {
            return -1;
        }
    }
    return -1;
}

// {====== The page ======}

const {server, port} = await serve({root: site, port: 0, log: false});
const browser = await chromium.launch({
    executablePath: process.env.GFX_CHROMIUM || '/usr/bin/chromium',
    args: ['--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
           '--disable-background-networking', '--disable-component-update', '--disable-sync',
           '--disable-dev-shm-usage'],
});
const context = await browser.newContext({viewport: {width: 1400, height: 900},
                                          acceptDownloads: true});
const page = await context.newPage();
const pageErrors = [];
page.on('pageerror', (e) => pageErrors.push(String(e)));
// nothing but the site itself is fetched
const foreign = [];
page.on('request', (r) => {
    if (!r.url().startsWith(`http://127.0.0.1:${port}/`) && !r.url().startsWith('blob:') &&
        !r.url().startsWith('data:')) {
        foreign.push(r.url());
    }
});

async function setScript(text) {
    await page.click('.cm-content');
    await page.keyboard.press('Control+A');
    await page.keyboard.press('Delete');
    await page.keyboard.insertText(text);
}

async function editorText() {
    return page.$$eval('.cm-content .cm-line', (ls) => ls.map((l) => l.textContent).join('\n'));
}

async function runs() {
    return Number(await page.getAttribute('#status', 'data-runs') || 0);
}

// Run (the button, or Ctrl+Enter with key) and wait for the outcome.
async function run({key = false, timeout = 300000} = {}) {
    const n = await runs();
    if (key) {
        await page.click('.cm-content');
        await page.keyboard.press('Control+Enter');
    } else {
        await page.click('#run');
    }
    await page.waitForFunction((k) => Number(document.getElementById('status').dataset.runs || 0) > k,
                               n, {timeout});
    return {state: await page.getAttribute('#status', 'data-state'),
            status: await page.textContent('#status'),
            stderr: await page.$$eval('#output .stderr', (es) => es.map((e) => e.textContent).join('')),
            tabs: await page.$$eval('#outputs button', (bs) => bs.map((b) => b.textContent))};
}

async function canvasPixels() {
    return page.evaluate(() => {
        const c = document.getElementById('canvas');
        const d = c.getContext('2d').getImageData(0, 0, c.width, c.height);
        return {w: c.width, h: c.height, rgba: Array.from(d.data)};
    });
}

// Canvas against a decoded PNG: '' when equal, else what differs.
function comparePixels(got, want) {
    if (got.w !== want.w || got.h !== want.h) {
        return `canvas ${got.w}x${got.h}, CLI ${want.w}x${want.h}`;
    }
    let bad = 0, first = '';
    for (let i = 0; i < want.rgba.length; i += 4) {
        const a = want.rgba[i + 3];
        const tol = a === 255 ? 0 : a === 0 ? 255 : Math.ceil(255 / a);
        let ok = Math.abs(got.rgba[i + 3] - a) <= (a === 255 ? 0 : 1);
        for (let c = 0; c < 3 && ok; c++) {
            ok = Math.abs(got.rgba[i + c] - want.rgba[i + c]) <= tol;
        }
        if (!ok) {
            if (!bad) {
                const p = i / 4;
                first = `first at (${p % want.w}, ${Math.floor(p / want.w)}): canvas ` +
                    `${got.rgba.slice(i, i + 4).join(',')}, CLI ${Array.from(want.rgba.slice(i, i + 4)).join(',')}`;
            }
            bad++;
        }
    }
    return bad ? `${bad} of ${want.w * want.h} pixels differ; ${first}` : '';
}

async function selectTab(name) {
    await page.click(`#outputs button:text-is("${name}")`);
}

async function download(to) {
    const [d] = await Promise.all([page.waitForEvent('download'), page.click('#download')]);
    await d.saveAs(to);
    return {name: d.suggestedFilename(), bytes: fs.readFileSync(to)};
}

async function openExample(file) {
    await page.selectOption('#examples', file);
    await page.waitForFunction((f) => document.getElementById('file-name').textContent === f, file);
}

try {
    await page.goto(`http://127.0.0.1:${port}/`);
    await page.waitForSelector('body[data-ready=true]', {timeout: 120000});
    check(true, 'the page loaded and the module started');

    // {====== A typed script ======}
    {
        await openExample('playground.gfx');
        const typed = 'canvas(120, 90)\nsetbkcolor(WHITE); cleardevice()\n' +
            'setfillstyle(SOLID_FILL, RED); bar(10, 10, 60, 50)\n' +
            'setcolor(BLUE); circle(80, 55, 25)\nsetcolor(GREEN); line(0, 89, 119, 0)\n';
        await page.click('.cm-content');
        await page.keyboard.press('Control+A');
        await page.keyboard.press('Delete');
        for (const line of typed.split('\n')) {
            await page.keyboard.type(line, {delay: 5});
            await page.keyboard.press('Escape'); // a completion list, if one is open
            await page.keyboard.press('Enter');
        }
        const text = await editorText();
        check(text.trimEnd() === typed.trimEnd(), 'the script typed into the editor is what was typed',
              `editor holds:\n${text}`);
        const r = await run({key: true});
        check(r.state === 'ok', 'Ctrl+Enter runs it', r.status + r.stderr);
        const c = cli('playground.gfx', text);
        const want = readPng(path.join(c.out, 'playground.png'));
        const diff = comparePixels(await canvasPixels(), want);
        check(!diff, 'the canvas holds the pixels of the CLI\'s playground.png', diff);
    }

    // {====== Every example ======}
    const examples = only.length ? only : fs.readdirSync(path.join(root, 'examples'))
        .filter((f) => f.endsWith('.gfx')).sort();
    for (const file of examples) {
        await openExample(file);
        const r = await run();
        const outDir = path.join(scratch, `ex-${file}`);
        const native = spawnSync(gfxlab, ['-q', '-o', outDir, file],
                                 {cwd: path.join(root, 'examples'), encoding: 'utf8'});
        if (!check(r.state === 'ok' && native.status === 0, `${file}: runs in the page and in the CLI`,
                   `page: ${r.status} ${r.stderr}\nCLI: exit ${native.status} ${native.stderr}`)) {
            continue;
        }
        const cliFiles = fs.readdirSync(outDir, {recursive: true})
            .filter((f) => fs.statSync(path.join(outDir, f)).isFile()).sort();
        check(JSON.stringify([...r.tabs].sort()) === JSON.stringify(cliFiles),
              `${file}: the page lists the files the CLI wrote`,
              `page: ${r.tabs.join(' ')}\nCLI: ${cliFiles.join(' ')}`);
        for (const f of cliFiles.filter((x) => r.tabs.includes(x))) {
            await selectTab(f);
            if (/\.png$/.test(f)) {
                const diff = comparePixels(await canvasPixels(), readPng(path.join(outDir, f)));
                check(!diff, `${file}: ${f} on the canvas is the CLI's ${f}`, diff);
            } else if (/\.gif$/.test(f)) {
                const d = await download(path.join(scratch, `dl-${path.basename(f)}`));
                check(d.bytes.equals(fs.readFileSync(path.join(outDir, f))),
                      `${file}: ${f} downloaded is the CLI's ${f} byte for byte`);
            }
        }
    }

    // {====== An error, marked on its line ======}
    {
        await openExample('playground.gfx');
        const src = 'canvas(100, 100)\nsetcolor(RED)\nlet r = 10\ncircle(50, 50, "big")\n';
        await setScript(src);
        const r = await run();
        const c = cli('playground.gfx', src);
        check(r.state === 'error' && c.rc === 70, 'a runtime error fails the run (exit 70 in both)',
              `page: ${r.status}; CLI exit ${c.rc}`);
        check(r.stderr === c.stderr, 'the page shows the CLI\'s standard error',
              `page:\n${r.stderr}\nCLI:\n${c.stderr}`);
        const m = /^playground\.gfx:(\d+):(\d+): error: (.*)$/m.exec(c.stderr);
        const where = await page.$$eval('#problems li.error .where', (es) => es.map((e) => e.textContent));
        check(m && m[1] === '4' && where[0] === `${m[1]}:${m[2]}`,
              'the problem is listed at line:col of the CLI\'s message',
              `listed: ${where.join(', ')}; CLI: ${m && m[0]}`);
        const marked = await page.$$eval('.cm-line.cm-error-line', (ls) =>
            ls.map((l) => [l.dataset.diagLine, l.textContent]));
        check(marked.length === 1 && marked[0][0] === '4' && marked[0][1] === 'circle(50, 50, "big")',
              'line 4 and only it is marked in the editor', JSON.stringify(marked));
        const lint = await page.$$eval('.cm-lintRange-error', (es) => es.map((e) => e.textContent));
        check(lint.length === 1 && lint[0].length > 0 && 'circle(50, 50, "big")'.includes(lint[0]),
              'the error\'s span is underlined in its line', JSON.stringify(lint));
        // a syntax error too
        const bad = 'canvas(100, 100)\nlet x = (1 +\nline(0, 0, 10, 10)\n';
        await setScript(bad);
        const r2 = await run();
        const c2 = cli('playground.gfx', bad);
        check(r2.state === 'error' && c2.rc === 65 && r2.stderr === c2.stderr,
              'a syntax error: exit 65 and the CLI\'s text', `page:\n${r2.stderr}\nCLI:\n${c2.stderr}`);
        const m2 = /^playground\.gfx:(\d+):/m.exec(c2.stderr);
        const marked2 = await page.$$eval('.cm-line.cm-error-line', (ls) => ls.map((l) => l.dataset.diagLine));
        check(m2 && marked2.includes(m2[1]), `the syntax error's line (${m2 && m2[1]}) is marked`,
              JSON.stringify(marked2));
    }

    // {====== Stop ======}
    {
        await setScript('canvas(100, 100)\nlet n = 0\nwhile true { n += 1 }\n');
        const n = await runs();
        await page.click('#run');
        await page.waitForSelector('#status[data-state=running]');
        await page.waitForTimeout(1500);
        const still = await page.getAttribute('#status', 'data-state');
        const t0 = Date.now();
        // the page answers while the loop runs: the reference can be searched
        await page.fill('#ref-search', 'circle');
        const hits = await page.textContent('#ref-count');
        check(still === 'running' && hits.length > 0, 'an endless loop runs without freezing the page',
              `state ${still}, reference count "${hits}"`);
        await page.click('#stop');
        await page.waitForFunction((k) => Number(document.getElementById('status').dataset.runs || 0) > k,
                                   n, {timeout: 10000});
        const st = await page.getAttribute('#status', 'data-state');
        check(st === 'stopped' && Date.now() - t0 < 5000, 'Stop ends it at once',
              `${st}: ${await page.textContent('#status')}`);
        await setScript('canvas(10, 10)\nprint("after stop")\nputpixel(1, 1, RED)\n');
        const r = await run();
        const out = await page.textContent('#output');
        check(r.state === 'ok' && out.includes('after stop'), 'the next run works', r.status + out);
        // the CLI's limit stops it too, with the CLI's text
        await page.fill('#args', '--max-steps 100000');
        await setScript('canvas(100, 100)\nlet n = 0\nwhile true { n += 1 }\n');
        const r2 = await run();
        const c = cli('playground.gfx', 'canvas(100, 100)\nlet n = 0\nwhile true { n += 1 }\n',
                      {args: ['--max-steps', '100000']});
        check(r2.state === 'error' && r2.stderr === c.stderr && c.rc === 70,
              'a step limit stops the run with the CLI\'s message', `page:\n${r2.stderr}\nCLI:\n${c.stderr}`);
        await page.fill('#args', '');
        await page.dispatchEvent('#args', 'change');
    }

    // {====== A 10-frame animation ======}
    {
        const src = 'canvas(80, 60)\nframes(10, delay: 20) {\n  setbkcolor(WHITE); cleardevice()\n' +
            '  setfillstyle(SOLID_FILL, rgb(25 * frame, 0, 255 - 25 * frame))\n' +
            '  bar(8 * frame, 10, 8 * frame + 10, 50)\n}\nsave("ten.gif")\n';
        await setScript(src);
        const r = await run();
        check(r.state === 'ok' && r.tabs.includes('ten.gif'), 'the animation runs', r.status + r.stderr);
        const info = await page.textContent('#frame-info');
        check(!(await page.isHidden('#player')) && /\/10 · 20 cs$/.test(info),
              'the player shows 10 frames of 20 cs', info);
        // the frames the player draws, with the time each appeared
        const seen = await page.evaluate(() => new Promise((resolve) => {
            const list = [];
            const obs = new MutationObserver(() => list.push(
                [document.getElementById('frame-info').textContent, performance.now()]));
            obs.observe(document.getElementById('frame-info'), {childList: true, characterData: true,
                                                                subtree: true});
            setTimeout(() => { obs.disconnect(); resolve(list); }, 2500);
        }));
        const order = seen.map(([t]) => Number(/frame (\d+)/.exec(t)[1]));
        const gaps = seen.slice(1).map(([, t], i) => t - seen[i][1]).sort((a, b) => a - b);
        const med = gaps.length ? gaps[gaps.length >> 1] : 0;
        const steps = order.slice(1).every((k, i) => k === order[i] % 10 + 1);
        check(order.length >= 8 && steps && med > 170 && med < 260,
              'it plays frame after frame at 200 ms each',
              `frames ${order.join(',')}; median gap ${med.toFixed(0)} ms`);
        await page.click('#play'); // pause
        for (const k of [0, 4, 9]) {
            await page.fill('#frame-slider', String(k));
            const c = cli('playground.gfx', src, {args: ['--frame', String(k)]});
            const diff = comparePixels(await canvasPixels(), readPng(path.join(c.out, 'playground.png')));
            check(c.rc === 0 && !diff, `frame ${k} on the canvas is the CLI's --frame ${k}`, diff);
        }
        await selectTab('ten.gif');
        const d = await download(path.join(scratch, 'ten.gif'));
        const c = cli('playground.gfx', src);
        const want = fs.readFileSync(path.join(c.out, 'ten.gif'));
        check(d.name === 'ten.gif' && gifFrames(d.bytes) === 10,
              'Download GIF saves ten.gif with 10 frames', `${d.name}, ${gifFrames(d.bytes)} frames`);
        check(d.bytes.equals(want), 'the downloaded GIF is the CLI\'s byte for byte');
    }

    // {====== A photo, loaded and blurred ======}
    {
        // a JPEG as a camera writes it: the browser's own encoder, from a sample photo
        const encode = (type) => page.evaluate(async (t) => {
            const bmp = await createImageBitmap(await (await fetch('lab/data/coffee.png')).blob());
            const c = new OffscreenCanvas(240, 160);
            c.getContext('2d').drawImage(bmp, -100, -80);
            const blob = await c.convertToBlob({type: t, quality: 0.9});
            return [blob.type, Array.from(new Uint8Array(await blob.arrayBuffer()))];
        }, type);
        const [jtype, jbytes] = await encode('image/jpeg');
        const jpg = path.join(scratch, 'snap.jpg');
        fs.writeFileSync(jpg, Buffer.from(jbytes));
        check(jtype === 'image/jpeg' && jbytes[0] === 0xff && jbytes[1] === 0xd8,
              'Chromium made a JPEG photo to pick');
        await page.setInputFiles('#photo-input', jpg);
        await page.waitForSelector('#photo-box:not([hidden])');
        const note = await page.textContent('#photo-name');
        check(note === 'load("snap.jpg")', 'the page says how to load the photo', note);
        const src = 'let p = load("snap.jpg")\ncanvas(240, 160)\nimage(p)\ngaussian_blur(3)\n';
        await setScript(src);
        const r = await run();
        check(r.state === 'ok', 'the photo loads and blurs', r.status + r.stderr);
        const c = cli('playground.gfx', src, {files: {'snap.jpg': jpg}});
        const want = readPng(path.join(c.out, 'playground.png'));
        const diff = comparePixels(await canvasPixels(), want);
        check(!diff, 'the blurred photo on the canvas is the CLI\'s', diff);
        // and it is really blurred: no pixel equals the sharp photo's everywhere
        const sharp = readPng(path.join(cli('playground.gfx', 'canvas(240, 160)\nimage(load("snap.jpg"))\n',
                                            {files: {'snap.jpg': jpg}}).out, 'playground.png'));
        check(comparePixels(sharp, want) !== '', 'the blurred picture differs from the sharp photo');
        const png = await download(path.join(scratch, 'dl.png'));
        const dl = readPng(path.join(scratch, 'dl.png'));
        check(png.name === 'playground.png' && !comparePixels(dl, want) && png.bytes.equals(
            fs.readFileSync(path.join(c.out, 'playground.png'))), 'Download PNG saves the CLI\'s playground.png');
        // a format the runtime does not read: decoded by the browser, given as a PNG
        const [wtype, wbytes] = await encode('image/webp');
        if (wtype === 'image/webp') {
            const webp = path.join(scratch, 'pic.webp');
            fs.writeFileSync(webp, Buffer.from(wbytes));
            await page.setInputFiles('#photo-input', webp);
            await page.waitForFunction(() => document.getElementById('photo-name').textContent === 'load("pic.png")');
            await setScript('let p = load("pic.png")\nprint(p.width, p.height)\n');
            const rw = await run();
            check(rw.state === 'ok' && (await page.textContent('#output')).startsWith('240 160'),
                  'a WebP photo is decoded by the browser and loads as pic.png', rw.status + rw.stderr);
        } else {
            console.log('note: this Chromium encodes no WebP; the WebP photo check did not run');
        }
    }

    check(pageErrors.length === 0, 'no uncaught error on the page', pageErrors.join('\n'));
    check(foreign.length === 0, 'nothing is fetched from anywhere but the site', foreign.join('\n'));
} catch (e) {
    check(false, 'the test ran to its end', String(e.stack || e));
} finally {
    await browser.close();
    server.close();
    fs.rmSync(scratch, {recursive: true, force: true});
}
console.log(fails ? `${fails} of ${fails + passes} checks failed` : `all ${passes} checks passed`);
process.exit(fails ? 1 : 0);
