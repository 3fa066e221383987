// site.mjs: put the playground's static site together.
//
//   node web/tools/site.mjs MODULE-DIR SITE-DIR
//
// MODULE-DIR holds gfxlab.js and gfxlab.wasm (the emscripten build). The
// page and the worker are bundled with esbuild; the examples (scripts,
// data/, models/) go to lab/ with an index; the fonts the CLI uses go to
// fonts/; every text file and the module get a .gz beside them, which
// serve.mjs sends to browsers that accept gzip.
import {build} from 'esbuild';
import fs from 'node:fs';
import path from 'node:path';
import zlib from 'node:zlib';
import {fileURLToPath} from 'node:url';

const here = path.dirname(fileURLToPath(import.meta.url));
const web = path.resolve(here, '..');
const root = path.resolve(web, '..');
const [moduleDir, siteDir] = process.argv.slice(2).map((p) => path.resolve(p));
if (!moduleDir || !siteDir) {
    console.error('usage: node web/tools/site.mjs MODULE-DIR SITE-DIR');
    process.exit(64);
}
// The fonts of runtime/text (family names to files), from fonts-dejavu-core.
const FONT_DIR = process.env.GFX_FONT_DIR || '/usr/share/fonts/truetype/dejavu';
const FONTS = ['DejaVuSans.ttf', 'DejaVuSans-Bold.ttf', 'DejaVuSerif.ttf', 'DejaVuSerif-Bold.ttf',
               'DejaVuSansMono.ttf', 'DejaVuSansMono-Bold.ttf'];

function copy(from, to) {
    fs.mkdirSync(path.dirname(to), {recursive: true});
    fs.copyFileSync(from, to);
}

// Every file under dir, relative to it.
function walk(dir, rel = '') {
    const out = [];
    for (const e of fs.readdirSync(path.join(dir, rel), {withFileTypes: true})) {
        const r = rel ? `${rel}/${e.name}` : e.name;
        if (e.isDirectory()) {
            out.push(...walk(dir, r));
        } else {
            out.push(r);
        }
    }
    return out.sort();
}

// The first sentence of an example's opening comment, for the menu.
function titleOf(file, text) {
    const lines = [];
    for (const line of text.split('\n')) {
        const m = /^\s*\/\/\s?(.*)$/.exec(line);
        if (!m) {
            break;
        }
        lines.push(m[1].trim());
    }
    let t = lines.join(' ').replace(/^\S+\.gfx:\s*/, '').replace(/^Lab \d+:\s*/, '');
    t = t.split(/(?<=[a-z)])\.\s/)[0].replace(/[.,:;]$/, '');
    t = t.charAt(0).toUpperCase() + t.slice(1);
    return t.length > 72 ? t.slice(0, 70).replace(/\s+\S*$/, '') + '…' : t;
}

function groupOf(file) {
    return file.startsWith('lab') ? 'Labs' : file.startsWith('anim') ? 'Animations' : 'More';
}

function lab() {
    const src = path.join(root, 'examples');
    const files = walk(src);
    for (const f of files) {
        copy(path.join(src, f), path.join(siteDir, 'lab', f));
    }
    const examples = files.filter((f) => /^[^/]+\.gfx$/.test(f)).map((f) => ({
        file: f, group: groupOf(f), title: titleOf(f, fs.readFileSync(path.join(src, f), 'utf8')),
    }));
    const order = ['Labs', 'Animations', 'More'];
    examples.sort((a, b) => order.indexOf(a.group) - order.indexOf(b.group) ||
                  a.file.localeCompare(b.file));
    const data = files.filter((f) => !f.endsWith('.gfx'));
    return {examples, files: data};
}

function fonts() {
    const have = [];
    for (const f of FONTS) {
        const from = path.join(FONT_DIR, f);
        if (fs.existsSync(from)) {
            copy(from, path.join(siteDir, 'fonts', f));
            have.push(f);
        } else {
            console.warn(`site: ${from} is missing (install fonts-dejavu-core): text in that font fails`);
        }
    }
    return have;
}

async function bundle() {
    const common = {bundle: true, minify: true, target: ['chrome100', 'firefox100', 'safari15'],
                    legalComments: 'none', logLevel: 'warning'};
    await build({...common, entryPoints: [path.join(web, 'src/main.js')], format: 'iife',
                 outfile: path.join(siteDir, 'app.js')});
    await build({...common, entryPoints: [path.join(web, 'src/worker.js')], format: 'iife',
                 outfile: path.join(siteDir, 'worker.js')});
    await build({...common, entryPoints: [path.join(web, 'src/app.css')],
                 outfile: path.join(siteDir, 'app.css')});
}

// Not the files the worker reads on first use (lab/data, lab/models,
// fonts/): its lazy files want their plain length from the server.
function gzipAll() {
    for (const f of walk(siteDir)) {
        if (/^[^/]+\.(html|js|css|wasm)$/.test(f) || /^lab\/[^/]+\.(json|gfx)$/.test(f)) {
            const p = path.join(siteDir, f);
            fs.writeFileSync(p + '.gz', zlib.gzipSync(fs.readFileSync(p), {level: 9}));
        }
    }
}

fs.rmSync(siteDir, {recursive: true, force: true});
fs.mkdirSync(siteDir, {recursive: true});
await bundle();
copy(path.join(web, 'index.html'), path.join(siteDir, 'index.html'));
copy(path.join(moduleDir, 'gfxlab.js'), path.join(siteDir, 'gfxlab.js'));
copy(path.join(moduleDir, 'gfxlab.wasm'), path.join(siteDir, 'gfxlab.wasm'));
const {examples, files} = lab();
const index = {examples, files, fonts: fonts(), start: 'hello.gfx'};
fs.writeFileSync(path.join(siteDir, 'lab', 'index.json'), JSON.stringify(index, null, 1) + '\n');
gzipAll();
let total = 0;
for (const f of ['index.html', 'app.js', 'app.css', 'worker.js', 'gfxlab.js', 'gfxlab.wasm',
                 'lab/index.json']) {
    total += fs.statSync(path.join(siteDir, f + '.gz')).size;
}
console.log(`site: ${siteDir} (${examples.length} examples; the page loads ` +
            `${(total / 1024).toFixed(0)} KiB gzipped)`);
