// The playground's worker: gfxlab's WebAssembly module runs here, so a long
// run never blocks the page (the page's Stop button terminates the worker).
//
// A run is gfxlab's own command line (gfx_web_main) in the module's
// in-memory file system:
//   /lab            the script's folder: the examples' data/ and models/
//                   (fetched from the site on first read), the user's photos,
//                   and the script itself; the working directory
//   /lab/out        the output folder (-o out), emptied before each run
//   /usr/share/fonts/truetype/dejavu   the fonts, where the CLI finds them,
//                   fetched on first use
//   /usr/share/gfxlab/samples          the sample photos, which every script
//                   may load by name (a link to /lab/data)
// The files the run wrote are decoded by the runtime's own decoders and sent
// to the page with their bytes, for display and download.
//
// Messages in:  {type: 'init', module, base, lab, fonts}
//               {type: 'run', id, name, source, args}
//               {type: 'file', name, bytes, png}     (a photo; png: RGBA to encode)
//               {type: 'reference'}
// Messages out: {type: 'ready'} | {type: 'stream', out, err}
//               {type: 'done', id, ...} | {type: 'reference', text}
//               {type: 'crash', message} | {type: 'file', name, error}

/* global createGfxlab, importScripts */

const OUT_CAP = 4 << 20; // bytes of printed text kept per stream per run
const STREAM_EVERY_MS = 60;

let M = null; // the module
let capture = null; // the run's captured output, or null outside runs
let sentAt = 0;

function streamText(kind, line) {
    if (!capture) {
        return;
    }
    const c = capture[kind];
    if (c.bytes < OUT_CAP) {
        c.text += line + '\n';
        c.fresh += line + '\n';
    } else {
        c.dropped += line.length + 1;
    }
    c.bytes += line.length + 1;
    const now = performance.now();
    if (now - sentAt > STREAM_EVERY_MS) {
        flushStream();
        sentAt = now;
    }
}

function flushStream() {
    if (!capture || (!capture.out.fresh && !capture.err.fresh)) {
        return;
    }
    self.postMessage({type: 'stream', out: capture.out.fresh, err: capture.err.fresh});
    capture.out.fresh = '';
    capture.err.fresh = '';
}

function newCapture() {
    const s = () => ({text: '', fresh: '', bytes: 0, dropped: 0});
    return {out: s(), err: s()};
}

// {====== File system ======}

function mkdirs(path) {
    let p = '';
    for (const part of path.split('/').filter(Boolean)) {
        p += '/' + part;
        try {
            M.FS.mkdir(p);
        } catch (e) {
            // exists
        }
    }
}

// A file of the site fetched when a run first reads it. Emscripten's lazy
// file copies what is read byte by byte through a getter, which for a font
// read at every run of a text animation (750 KB, twice) is a good part of
// the run: on first read its contents become one plain array, and reads
// copy from it in one piece.
function lazy(dir, name, url) {
    mkdirs(dir);
    const node = M.FS.createLazyFile(dir, name, url, true, false);
    node.stream_ops.read = (stream, buffer, offset, length, position) => {
        M.FS.forceLoadFile(node);
        let c = node.contents;
        if (!(c instanceof Uint8Array)) {
            // emscripten's LazyUint8Array: whole chunks from its getter
            const plain = new Uint8Array(c.length), size = c.chunkSize;
            for (let k = 0; k * size < plain.length; k++) {
                plain.set(c.getter(k).subarray(0, plain.length - k * size), k * size);
            }
            node.contents = c = plain;
        }
        if (position >= c.length) {
            return 0;
        }
        const n = Math.min(c.length - position, length);
        buffer.set(c.subarray(position, position + n), offset);
        return n;
    };
}

function removeTree(path) {
    let st;
    try {
        st = M.FS.stat(path);
    } catch (e) {
        return;
    }
    if (M.FS.isDir(st.mode)) {
        for (const n of M.FS.readdir(path)) {
            if (n !== '.' && n !== '..') {
                removeTree(path + '/' + n);
            }
        }
        M.FS.rmdir(path);
    } else {
        M.FS.unlink(path);
    }
}

// A plain file name for the script (it names the implicit output file).
function scriptName(name) {
    let n = String(name || 'playground.gfx').replace(/[^A-Za-z0-9_.-]/g, '_');
    if (!n.endsWith('.gfx')) {
        n += '.gfx';
    }
    return n.replace(/^\.+/, '_');
}

// {====== Calling C ======}

function withStrings(strings, fn) {
    const ptrs = strings.map((s) => {
        const n = M.lengthBytesUTF8(s) + 1;
        const p = M._malloc(n);
        M.stringToUTF8(s, p, n);
        return p;
    });
    const argv = M._malloc(4 * (ptrs.length + 1));
    ptrs.forEach((p, i) => M.HEAPU32[(argv >> 2) + i] = p >>> 0);
    M.HEAPU32[(argv >> 2) + ptrs.length] = 0;
    try {
        return fn(ptrs, argv);
    } finally {
        ptrs.forEach((p) => M._free(p));
        M._free(argv);
    }
}

function gfxMain(args) {
    const argvList = ['gfxlab', ...args];
    return withStrings(argvList, (ptrs, argv) => M._gfx_web_main(argvList.length, argv));
}

// Decode a PNG, GIF or JPEG file of the file system with the runtime's
// decoders: {w, h, loop, frames: [{rgba, delay}]} or {error}.
function decode(path) {
    return withStrings([path], (ptrs) => {
        const p = M._gfx_web_open(ptrs[0]);
        if (!p) {
            return {error: 'out of memory'};
        }
        try {
            const err = M._gfx_web_error(p);
            if (err) {
                return {error: M.UTF8ToString(err)};
            }
            const w = M._gfx_web_width(p), h = M._gfx_web_height(p);
            const frames = [];
            for (let k = 0, n = M._gfx_web_frames(p); k < n; k++) {
                const px = M._gfx_web_pixels(p, k) >>> 0;
                if (!px) {
                    return {error: `frame ${k} of ${path} is not packed`};
                }
                frames.push({rgba: M.HEAPU8.slice(px, px + w * h * 4).buffer,
                             delay: M._gfx_web_delay(p, k)});
            }
            return {w, h, loop: M._gfx_web_loop(p), frames};
        } finally {
            M._gfx_web_close(p);
        }
    });
}

// A GIF's frames, read out one by one as the runtime's reader decodes them
// (bytes: the file): {w, h, loop, frames: [{rgba, delay}]} or {error}.
function decodeGif(path, bytes) {
    const data = M._malloc(Math.max(bytes.length, 1));
    if (!data) {
        return {error: 'out of memory'};
    }
    M.HEAPU8.set(bytes, data);
    const g = withStrings([path], (ptrs) => M._gfx_web_gif_open(ptrs[0], data, bytes.length));
    if (!g) {
        return {error: 'out of memory'};
    }
    try {
        const frames = [];
        let rc;
        while ((rc = M._gfx_web_gif_next(g)) === 1) {
            const n = M._gfx_web_gif_width(g) * M._gfx_web_gif_height(g) * 4;
            const px = M._gfx_web_gif_pixels(g) >>> 0;
            frames.push({rgba: M.HEAPU8.slice(px, px + n).buffer, delay: M._gfx_web_gif_delay(g)});
        }
        if (rc < 0) {
            return {error: M.UTF8ToString(M._gfx_web_gif_error(g))};
        }
        return {w: M._gfx_web_gif_width(g), h: M._gfx_web_gif_height(g),
                loop: M._gfx_web_gif_loop(g), frames};
    } finally {
        M._gfx_web_gif_close(g);
    }
}

// {====== Messages ======}

async function init(m) {
    M = await createGfxlab({
        print: (line) => streamText('out', line),
        printErr: (line) => streamText('err', line),
        instantiateWasm(imports, receive) {
            WebAssembly.instantiate(m.module, imports).then((inst) => receive(inst));
            return {};
        },
    });
    for (const f of m.lab) {
        const slash = f.lastIndexOf('/');
        lazy('/lab' + (slash >= 0 ? '/' + f.slice(0, slash) : ''), f.slice(slash + 1),
             m.base + 'lab/' + f);
    }
    for (const f of m.fonts) {
        lazy('/usr/share/fonts/truetype/dejavu', f, m.base + 'fonts/' + f);
    }
    mkdirs('/usr/share/gfxlab');
    M.FS.symlink('/lab/data', '/usr/share/gfxlab/samples');
    mkdirs('/lab/out');
    M.FS.chdir('/lab');
    self.postMessage({type: 'ready'});
}

// Every file under /lab/out, as names relative to it.
function walk(dir, rel, list) {
    for (const n of M.FS.readdir(dir)) {
        if (n === '.' || n === '..') {
            continue;
        }
        const st = M.FS.stat(dir + '/' + n);
        if (M.FS.isDir(st.mode)) {
            walk(dir + '/' + n, rel + n + '/', list);
        } else {
            list.push(rel + n);
        }
    }
    return list;
}

// The files the run wrote, in the order they were last written (the
// in-memory file system keeps times to the millisecond), then by name.
function collectOutputs() {
    const mtime = (n) => M.FS.stat('/lab/out/' + n).mtime.getTime();
    const names = walk('/lab/out', '', []).sort((a, b) => mtime(a) - mtime(b) ||
                                                    (a < b ? -1 : a > b ? 1 : 0));
    const outputs = [], transfer = [];
    for (const name of names) {
        const path = '/lab/out/' + name;
        const bytes = M.FS.readFile(path);
        const o = {name, bytes: bytes.buffer};
        transfer.push(o.bytes);
        if (/\.(png|gif|jpe?g)$/i.test(name)) {
            const gif = /^GIF8[79]a$/.test(String.fromCharCode(...bytes.subarray(0, 6)));
            const pic = gif ? decodeGif(path, bytes) : decode(path);
            Object.assign(o, pic);
            for (const f of pic.frames || []) {
                transfer.push(f.rgba);
            }
        }
        outputs.push(o);
    }
    return {outputs, transfer};
}

function run(m) {
    const name = scriptName(m.name);
    removeTree('/lab/out');
    mkdirs('/lab/out');
    try {
        M.FS.unlink('/lab/' + name); // an example's fetched copy, or the last run's
    } catch (e) {
        // none
    }
    M.FS.writeFile('/lab/' + name, m.source);
    capture = newCapture();
    sentAt = performance.now();
    const t0 = performance.now();
    let rc;
    try {
        rc = gfxMain(['-o', 'out', ...(m.args || []), name]);
    } catch (e) {
        flushStream();
        capture = null;
        self.postMessage({type: 'crash', id: m.id, message: String(e && e.message || e),
                          stack: String(e && e.stack)});
        return;
    }
    const ms = performance.now() - t0;
    flushStream();
    const c = capture;
    capture = null;
    const t1 = performance.now();
    const {outputs, transfer} = collectOutputs();
    const readMs = performance.now() - t1;
    self.postMessage({type: 'done', id: m.id, name, rc, ms, readMs, outputs,
                      stdout: c.out.text, stderr: c.err.text,
                      dropped: c.out.dropped + c.err.dropped}, transfer);
}

function reference() {
    capture = newCapture();
    gfxMain(['--list-builtins', '--markdown']);
    const text = capture.out.text;
    capture = null;
    self.postMessage({type: 'reference', text});
}

// A photo for load(): its own bytes when the runtime reads the format, else
// the browser's decoding of it, written as a PNG by the runtime's encoder.
function addFile(m) {
    const path = '/lab/' + m.name;
    try {
        M.FS.unlink(path);
    } catch (e) {
        // new
    }
    if (!m.rgba) {
        M.FS.writeFile(path, new Uint8Array(m.bytes));
        self.postMessage({type: 'file', name: m.name});
        return;
    }
    const px = M._malloc(m.rgba.byteLength);
    M.HEAPU8.set(new Uint8Array(m.rgba), px);
    const errp = M._malloc(256);
    const rc = withStrings([path], (ptrs) => M._gfx_web_write_png(ptrs[0], px, m.w, m.h,
                                                                    errp, 256));
    const error = rc ? M.UTF8ToString(errp) : null;
    M._free(px);
    M._free(errp);
    self.postMessage({type: 'file', name: m.name, error});
}

self.onmessage = (e) => {
    const m = e.data;
    try {
        if (m.type === 'init') {
            importScripts(m.base + 'gfxlab.js');
            init(m).catch((err) => self.postMessage({type: 'crash', message: String(err)}));
        } else if (m.type === 'run') {
            run(m);
        } else if (m.type === 'reference') {
            reference();
        } else if (m.type === 'file') {
            addFile(m);
        }
    } catch (err) {
        capture = null;
        self.postMessage({type: 'crash', id: m.id, message: String(err && err.message || err)});
    }
};
