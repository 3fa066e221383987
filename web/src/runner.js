// The page's side of the worker: it compiles the WebAssembly module once,
// starts a worker with it, runs scripts there, and on Stop terminates the
// worker and starts a fresh one (the module is reused, so that is quick).
// Photos the user added are given to every new worker again.

export class Runner {
    constructor({base, lab, fonts, onStream, onState}) {
        this.base = base;
        this.lab = lab;
        this.fonts = fonts;
        this.onStream = onStream;
        this.onState = onState || (() => {});
        this.files = new Map(); // name -> the 'file' message, for new workers
        this.pending = null; // {resolve, id} of the run in progress
        this.nextId = 1;
        this.module = null;
        this.ready = null;
    }

    async start() {
        if (!this.module) {
            const res = fetch(this.base + 'gfxlab.wasm');
            this.module = WebAssembly.compileStreaming
                ? await WebAssembly.compileStreaming(res)
                : await WebAssembly.compile(await (await res).arrayBuffer());
        }
        this.worker = new Worker(this.base + 'worker.js');
        this.waiters = new Map(); // message type -> resolve, for one-off requests
        this.ready = new Promise((resolve, reject) => {
            this.worker.onmessage = (e) => this.message(e.data, resolve, reject);
            this.worker.onerror = (e) => reject(new Error(e.message || 'the worker failed'));
        });
        this.worker.postMessage({type: 'init', module: this.module, base: this.base,
                                 lab: this.lab, fonts: this.fonts});
        await this.ready;
        for (const m of this.files.values()) {
            await this.request(m, 'file');
        }
    }

    message(m, resolveReady, rejectReady) {
        if (m.type === 'ready') {
            resolveReady();
        } else if (m.type === 'stream') {
            this.onStream(m.out, m.err);
        } else if (m.type === 'done' || m.type === 'crash') {
            if (m.type === 'crash' && !this.pending) {
                rejectReady(new Error(m.message));
            }
            this.finish(m);
        } else if (this.waiters.has(m.type)) {
            const w = this.waiters.get(m.type);
            this.waiters.delete(m.type);
            w(m);
        }
    }

    finish(m) {
        const p = this.pending;
        this.pending = null;
        this.onState('idle');
        if (p) {
            p.resolve(m);
        }
        if (m.type === 'crash') {
            console.error('gfxlab: the run ended in the browser:', m.stack || m.message);
            // the module's state is unknown after a trap: start afresh
            this.restart();
        }
    }

    request(msg, type) {
        return new Promise((resolve) => {
            this.waiters.set(type, resolve);
            this.worker.postMessage(msg);
        });
    }

    async reference() {
        await this.ready;
        return (await this.request({type: 'reference'}, 'reference')).text;
    }

    // Run a script: resolves with the worker's 'done' message, a 'crash'
    // message, or {type: 'stopped'} when stop() ended it.
    async run(name, source, args) {
        await this.ready;
        if (this.pending) {
            throw new Error('a run is in progress');
        }
        const id = this.nextId++;
        return new Promise((resolve) => {
            this.pending = {resolve, id};
            this.onState('running');
            this.worker.postMessage({type: 'run', id, name, source, args});
        });
    }

    get running() {
        return this.pending !== null;
    }

    // Terminate the worker (and the run in it), then start a new one.
    stop() {
        const p = this.pending;
        this.pending = null;
        this.worker.terminate();
        this.onState('idle');
        if (p) {
            p.resolve({type: 'stopped', id: p.id});
        }
        return this.restart();
    }

    restart() {
        if (this.worker) {
            this.worker.terminate();
        }
        this.ready = this.start();
        return this.ready;
    }

    // Put a photo into the script's folder: bytes as they are, or RGBA
    // pixels ({rgba, w, h}) to be written as a PNG. Resolves with the
    // worker's answer ({name, error}).
    async addFile(msg) {
        await this.ready;
        const m = {type: 'file', ...msg};
        this.files.set(m.name, m);
        return this.request(m, 'file'); // copied to the worker: kept here for the next one
    }
}
