// The playground page: the editor, the run (in a worker), the picture and
// the animation player, printed output and diagnostics, the builtin
// reference, the examples, photos, sharing and local storage.
import {Editor} from './editor.js';
import {Runner} from './runner.js';
import {PictureView} from './view.js';
import {ReferencePanel, parseReference} from './reference.js';
import {encodeFragment, decodeFragment, store} from './share.js';

const $ = (id) => document.getElementById(id);
const BASE = new URL('.', document.baseURI).href;
const SCRATCH = 'playground.gfx';

const state = {
    name: SCRATCH,        // the file being edited
    examples: [],         // [{file, title, group}]
    originals: new Map(), // example file -> its text as shipped
    outputs: [],          // the last run's files
    selected: -1,
    loading: false,       // the editor is being filled by the page, not the user
    fromLink: false,      // the editor holds a shared script not yet edited
    startedAt: 0,
    streamed: '',
    urls: [],             // object URLs to revoke on the next run
};

// {====== Status ======}

function setStatus(kind, text) {
    const s = $('status');
    s.dataset.state = kind;
    s.textContent = text;
}

function formatMs(ms) {
    return ms < 1000 ? `${Math.round(ms)} ms` : `${(ms / 1000).toFixed(2)} s`;
}

// {====== Diagnostics ======}

// The CLI's diagnostics on standard error: "file:line:col: error: message",
// then the source line and a caret line whose ^~~~ gives the span.
function parseDiagnostics(stderr, file) {
    const lines = stderr.split('\n'), list = [];
    for (let i = 0; i < lines.length; i++) {
        const m = /^(.+?):(\d+):(\d+): (error|warning|note): (.*)$/.exec(lines[i]);
        if (!m) {
            const plain = /^gfxlab: (error|warning): (.*)$/.exec(lines[i]);
            if (plain) {
                list.push({severity: plain[1], message: plain[2], line: 0, col: 0});
            }
            continue;
        }
        const d = {file: m[1], line: Number(m[2]), col: Number(m[3]),
                   severity: m[4] === 'note' ? 'info' : m[4], message: m[5], len: 1};
        if (/^\s*\d+ \| /.test(lines[i + 1] || '') && /^\s*\| /.test(lines[i + 2] || '')) {
            const caret = /\^(~*)/.exec(lines[i + 2]);
            if (caret) {
                d.len = 1 + caret[1].length;
            }
        }
        // the excerpt, then the call trace ("  in f(), called at ...")
        for (let j = i + 1; j < lines.length; j++) {
            if (/^ {2}(in |\.\.\. )/.test(lines[j])) {
                d.message += '\n' + lines[j].trim();
            } else if (!/^\s*(\d+ )?\| /.test(lines[j])) {
                break;
            }
        }
        d.ours = d.file === file;
        list.push(d);
    }
    return list;
}

function showProblems(diags) {
    const box = $('problems');
    box.replaceChildren();
    box.hidden = diags.length === 0;
    for (const d of diags) {
        const li = document.createElement('li');
        li.className = d.severity;
        const where = document.createElement(d.line && d.ours ? 'a' : 'span');
        where.className = 'where';
        where.textContent = d.line ? `${d.line}:${d.col}` : '—';
        if (d.line && d.ours) {
            where.href = '#';
            where.addEventListener('click', (e) => {
                e.preventDefault();
                editor.jumpTo(d.line, d.col);
            });
        }
        const msg = document.createElement('span');
        msg.className = 'msg';
        msg.textContent = `${d.severity}: ${d.message}`;
        li.append(where, ' ', msg);
        box.append(li);
    }
    editor.setDiagnostics(diags.filter((d) => d.ours && d.line));
}

// {====== Outputs ======}

const IMAGE = /\.(png|gif|jpe?g)$/i;

function mimeOf(name) {
    const ext = (/\.([^.]+)$/.exec(name) || ['', ''])[1].toLowerCase();
    return {png: 'image/png', gif: 'image/gif', jpg: 'image/jpeg', jpeg: 'image/jpeg',
            html: 'text/html', htm: 'text/html', txt: 'text/plain', json: 'application/json',
            csv: 'text/csv', svg: 'image/svg+xml'}[ext] || 'application/octet-stream';
}

function blobUrl(o) {
    if (!o.url) {
        o.url = URL.createObjectURL(new Blob([o.bytes], {type: mimeOf(o.name)}));
        state.urls.push(o.url);
    }
    return o.url;
}

function showOutputs(outputs) {
    for (const u of state.urls) {
        URL.revokeObjectURL(u);
    }
    state.urls = [];
    state.outputs = outputs;
    const tabs = $('outputs');
    tabs.replaceChildren();
    outputs.forEach((o, i) => {
        const b = document.createElement('button');
        b.type = 'button';
        b.role = 'tab';
        b.textContent = o.name;
        b.title = `${o.name}: ${o.bytes.byteLength} bytes` + (o.w ? `, ${o.w}x${o.h}` : '') +
            (o.frames && o.frames.length > 1 ? `, ${o.frames.length} frames` : '');
        b.addEventListener('click', () => select(i));
        tabs.append(b);
    });
    let pick = -1;
    outputs.forEach((o, i) => {
        if (o.frames) {
            pick = i;
        }
    });
    select(pick >= 0 ? pick : outputs.length - 1);
}

function select(i) {
    state.selected = i;
    [...$('outputs').children].forEach((b, j) => b.setAttribute('aria-selected', String(i === j)));
    const o = state.outputs[i];
    const frame = $('doc-frame'), text = $('text-output');
    frame.hidden = true;
    text.hidden = true;
    $('download').disabled = !o;
    $('download').textContent = o ? `Download ${/\.gif$/i.test(o.name) ? 'GIF' :
        /\.png$/i.test(o.name) ? 'PNG' : 'file'}` : 'Download';
    if (!o) {
        view.show(null);
        return;
    }
    if (o.frames) {
        view.show(o);
    } else {
        view.show(null);
        if (IMAGE.test(o.name) && o.error) {
            text.hidden = false;
            text.textContent = o.error;
        } else if (/\.html?$/i.test(o.name)) {
            showPage(o);
        } else {
            text.hidden = false;
            text.textContent = new TextDecoder().decode(o.bytes).slice(0, 200000);
        }
    }
}

// A web page the script wrote, with its images from the same run.
function showPage(o) {
    let html = new TextDecoder().decode(o.bytes);
    for (const other of state.outputs) {
        if (other !== o) {
            html = html.split(`"${other.name}"`).join(`"${blobUrl(other)}"`);
        }
    }
    const frame = $('doc-frame');
    frame.hidden = false;
    frame.srcdoc = html;
}

function download() {
    const o = state.outputs[state.selected];
    if (!o) {
        return;
    }
    const a = document.createElement('a');
    a.href = blobUrl(o);
    a.download = o.name.split('/').pop();
    document.body.append(a);
    a.click();
    a.remove();
}

// {====== Running ======}

function splitArgs(s) {
    return [...s.matchAll(/"([^"]*)"|'([^']*)'|(\S+)/g)].map((m) => m[1] ?? m[2] ?? m[3]);
}

let ticker = null;

// gfxlab's exit statuses (gfxlab --help)
const EXIT_NAMES = {0: 'ok', 64: 'usage error', 65: 'syntax error', 70: 'runtime error',
                    74: 'input/output error'};

async function run() {
    if (runner.running) {
        return;
    }
    const source = editor.text;
    $('output').textContent = '';
    state.streamed = '';
    showProblems([]);
    state.startedAt = performance.now();
    setStatus('running', 'Running…');
    ticker = setInterval(() => setStatus('running',
        `Running… ${formatMs(performance.now() - state.startedAt)}`), 200);
    let r;
    try {
        r = await runner.run(state.name, source, splitArgs($('args').value));
    } catch (e) {
        r = {type: 'crash', message: String(e.message || e)};
    }
    clearInterval(ticker);
    finishRun(r);
}

function finishRun(r) {
    finishOutcome(r);
    // for the tests and the benchmark: the run's time in the worker, and
    // from Run to the picture on the page
    // and the worker's time reading and decoding the files the run wrote
    $('status').dataset.runMs = r.ms === undefined ? '' : r.ms.toFixed(1);
    $('status').dataset.readMs = r.readMs === undefined ? '' : r.readMs.toFixed(1);
    $('status').dataset.totalMs = (performance.now() - state.startedAt).toFixed(1);
    $('status').dataset.runs = String(Number($('status').dataset.runs || 0) + 1);
}

function finishOutcome(r) {
    const ms = performance.now() - state.startedAt;
    if (r.type === 'stopped') {
        setStatus('stopped', `Stopped after ${formatMs(ms)}`);
        return;
    }
    if (r.type === 'crash') {
        setStatus('error', 'The browser ended the run');
        showProblems([{severity: 'error', line: 0, col: 0,
                       message: `the browser ended the run: ${r.message}`}]);
        return;
    }
    const out = $('output');
    out.textContent = r.stdout + (r.dropped ? `\n[${r.dropped} bytes of output not kept]\n` : '');
    if (r.stderr) {
        const err = document.createElement('span');
        err.className = 'stderr';
        err.textContent = r.stderr;
        out.append(err);
    }
    showProblems(parseDiagnostics(r.stderr, r.name));
    showOutputs(r.outputs);
    const what = EXIT_NAMES[r.rc] || 'error';
    setStatus(r.rc === 0 ? 'ok' : 'error',
              `${r.name}: ${what} (exit ${r.rc}) in ${formatMs(r.ms)}` +
              (r.outputs.length ? ` · ${r.outputs.length} file${r.outputs.length > 1 ? 's' : ''}` : ''));
}

function stop() {
    if (runner.running) {
        clearInterval(ticker);
        runner.stop();
    }
}

function onStream(out, err) {
    const o = $('output');
    if (o.textContent.length < 200000) {
        o.append(out);
        if (err) {
            const s = document.createElement('span');
            s.className = 'stderr';
            s.textContent = err;
            o.append(s);
        }
    }
}

// {====== Files, examples and storage ======}

function setFile(name, text, {fromLink = false} = {}) {
    state.name = name;
    state.fromLink = fromLink;
    state.loading = true;
    editor.text = text;
    state.loading = false;
    $('file-name').textContent = name;
    $('examples').value = state.examples.some((x) => x.file === name) ? name : SCRATCH;
    store.set('current', name);
    updateRevert();
    showProblems([]);
}

function onEdit(text) {
    if (state.loading) {
        return;
    }
    if (state.fromLink) {
        state.fromLink = false;
        history.replaceState(null, '', location.pathname + location.search);
    }
    store.set('file:' + state.name, text);
    store.set('current', state.name);
    updateRevert();
}

function updateRevert() {
    const orig = state.originals.get(state.name);
    $('revert').hidden = !state.examples.some((x) => x.file === state.name);
    $('revert').disabled = orig === undefined || orig === editor.text;
}

async function original(file) {
    if (!state.originals.has(file)) {
        const res = await fetch(BASE + 'lab/' + file);
        state.originals.set(file, await res.text());
    }
    return state.originals.get(file);
}

async function openFile(file) {
    const kept = store.get('file:' + file);
    if (file === SCRATCH) {
        setFile(file, kept ?? '');
        return;
    }
    const orig = await original(file);
    setFile(file, kept ?? orig);
}

async function revert() {
    const orig = await original(state.name);
    store.set('file:' + state.name, null);
    setFile(state.name, orig);
}

function fillExamples(examples) {
    const sel = $('examples');
    const mine = document.createElement('option');
    mine.value = SCRATCH;
    mine.textContent = 'Your own script (playground.gfx)';
    sel.append(mine);
    const groups = new Map();
    for (const x of examples) {
        if (!groups.has(x.group)) {
            const g = document.createElement('optgroup');
            g.label = x.group;
            groups.set(x.group, g);
            sel.append(g);
        }
        const o = document.createElement('option');
        o.value = x.file;
        o.textContent = `${x.file.replace(/\.gfx$/, '')} — ${x.title}`;
        groups.get(x.group).append(o);
    }
    sel.addEventListener('change', () => openFile(sel.value));
}

async function share() {
    const frag = await encodeFragment(state.name, editor.text);
    history.replaceState(null, '', frag);
    state.fromLink = false;
    const url = location.href;
    $('share-url').value = url;
    $('share-box').hidden = false;
    $('share-url').select();
    try {
        await navigator.clipboard.writeText(url);
        $('share-note').textContent = 'Link copied. The script travels inside the link; nothing is uploaded.';
    } catch (e) {
        $('share-note').textContent = 'Copy the link. The script travels inside the link; nothing is uploaded.';
    }
}

// {====== Photos ======}

const SAMPLES = ['data/coffee.png', 'data/astronaut.png'];

function fileKind(bytes) {
    const b = new Uint8Array(bytes, 0, Math.min(8, bytes.byteLength));
    if (b[0] === 0x89 && b[1] === 0x50 && b[2] === 0x4e && b[3] === 0x47) {
        return 'png';
    }
    if (b[0] === 0xff && b[1] === 0xd8 && b[2] === 0xff) {
        return 'jpeg';
    }
    if (b[0] === 0x47 && b[1] === 0x49 && b[2] === 0x46) {
        return 'gif';
    }
    return null;
}

// PNG, JPEG and GIF go in as they are (the runtime decodes them as the CLI
// does); other formats the browser can read are decoded here and written
// as a PNG.
async function addPhoto(file) {
    const bytes = await file.arrayBuffer();
    let name = file.name.replace(/[^A-Za-z0-9_.-]/g, '_').replace(/^\.+/, '_') || 'photo';
    let msg;
    if (fileKind(bytes)) {
        msg = {name, bytes};
    } else {
        let bmp;
        try {
            bmp = await createImageBitmap(new Blob([bytes]),
                                          {colorSpaceConversion: 'none', premultiplyAlpha: 'none'});
        } catch (e) {
            setStatus('error', `${file.name}: not an image this browser can read`);
            return;
        }
        const c = new OffscreenCanvas(bmp.width, bmp.height);
        const g = c.getContext('2d');
        g.drawImage(bmp, 0, 0);
        const px = g.getImageData(0, 0, bmp.width, bmp.height).data;
        name = name.replace(/\.[^.]*$/, '') + '.png';
        msg = {name, rgba: px.buffer, w: bmp.width, h: bmp.height};
    }
    const r = await runner.addFile(msg);
    if (r.error) {
        setStatus('error', `${file.name}: ${r.error}`);
        return;
    }
    showPhoto(name);
}

function showPhoto(name) {
    $('photo-box').hidden = false;
    $('photo-name').textContent = `load("${name}")`;
    $('photo-name').dataset.name = name;
    const uses = SAMPLES.some((s) => editor.text.includes(JSON.stringify(s)));
    $('photo-use').hidden = !uses;
}

// {====== Start ======}

let editor, runner, view, refPanel;

async function main() {
    const index = await (await fetch(BASE + 'lab/index.json')).json();
    state.examples = index.examples;
    editor = new Editor($('editor'), {text: '', onChange: onEdit, onRun: run,
                                      onHelp: (w) => refPanel.search(w)});
    view = new PictureView({
        stage: $('stage'), canvas: $('canvas'), coords: $('coords'),
        player: {box: $('player'), play: $('play'), prev: $('prev'), next: $('next'),
                 slider: $('frame-slider'), info: $('frame-info')},
    });
    refPanel = new ReferencePanel({
        input: $('ref-search'), list: $('ref-list'), count: $('ref-count'),
        onPick: (e) => editor.insert(e.constant ? e.name : e.name + '('),
    });
    fillExamples(index.examples);
    runner = new Runner({
        base: BASE, lab: index.files, fonts: index.fonts, onStream,
        onState: (s) => {
            $('run').disabled = s === 'running';
            $('stop').disabled = s !== 'running';
        },
    });

    const shared = location.hash ? await decodeFragment(location.hash) : null;
    if (shared && shared.text !== undefined) {
        setFile(shared.name, shared.text, {fromLink: true});
    } else {
        await openFile(store.get('current') || index.start);
        if (shared && shared.error) {
            setStatus('error', shared.error);
        }
    }
    $('args').value = store.get('args') || '';

    $('run').addEventListener('click', run);
    $('stop').addEventListener('click', stop);
    $('revert').addEventListener('click', revert);
    $('share').addEventListener('click', share);
    $('download').addEventListener('click', download);
    $('args').addEventListener('change', () => store.set('args', $('args').value));
    $('args').addEventListener('keydown', (e) => {
        if (e.key === 'Enter') {
            store.set('args', $('args').value);
            run();
        }
    });
    $('zoom').addEventListener('click', () => {
        const fit = !view.fit;
        view.setFit(fit);
        $('zoom').textContent = fit ? 'Fit' : '1:1';
        $('zoom').setAttribute('aria-pressed', String(!fit));
    });
    $('photo').addEventListener('click', () => $('photo-input').click());
    $('photo-input').addEventListener('change', async () => {
        for (const f of $('photo-input').files) {
            await addPhoto(f);
        }
        $('photo-input').value = '';
    });
    $('photo-insert').addEventListener('click', () =>
        editor.insert(`load("${$('photo-name').dataset.name}")`));
    $('photo-use').addEventListener('click', () => {
        for (const s of SAMPLES) {
            editor.replaceString(s, $('photo-name').dataset.name);
        }
        $('photo-use').hidden = true;
    });
    document.addEventListener('keydown', (e) => {
        if ((e.ctrlKey || e.metaKey) && e.key === 'Enter') {
            e.preventDefault();
            run();
        } else if (e.key === 'Escape' && runner.running) {
            stop();
        }
    });

    setStatus('loading', 'Loading gfxlab…');
    await runner.start();
    refPanel.set(parseReference(await runner.reference()));
    editor.setReference(refPanel.entries);
    $('run').disabled = false;
    setStatus('idle', 'Ready: Run or Ctrl+Enter');
    document.body.dataset.ready = 'true';
}

main().catch((e) => {
    setStatus('error', `The playground could not start: ${e.message || e}`);
});
