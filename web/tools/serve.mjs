// serve.mjs: the playground on localhost.
//
//   node web/tools/serve.mjs [--port N] [--host ADDR] [SITE-DIR]
//
// Serves the built site (default build/web/site, or $GFX_WEB_BUILD/site) on http://127.0.0.1:8080/:
// GET and HEAD, the right content types (application/wasm for streaming
// compilation), the .gz beside a file when the browser accepts gzip. It
// only reads files under the site folder and listens on loopback unless
// --host says otherwise. Nothing else: the page runs entirely in the browser.
import http from 'node:http';
import fs from 'node:fs';
import path from 'node:path';
import {fileURLToPath} from 'node:url';

const TYPES = {
    '.html': 'text/html; charset=utf-8', '.js': 'text/javascript; charset=utf-8',
    '.css': 'text/css; charset=utf-8', '.json': 'application/json; charset=utf-8',
    '.wasm': 'application/wasm', '.png': 'image/png', '.gif': 'image/gif',
    '.jpg': 'image/jpeg', '.ttf': 'font/ttf', '.gfx': 'text/plain; charset=utf-8',
    '.obj': 'text/plain; charset=utf-8', '.md': 'text/markdown; charset=utf-8',
    '.svg': 'image/svg+xml',
};

export function serve({root, port = 8080, host = '127.0.0.1', log = true}) {
    root = path.resolve(root);
    const server = http.createServer((req, res) => {
        if (req.method !== 'GET' && req.method !== 'HEAD') {
            res.writeHead(405, {Allow: 'GET, HEAD'}).end();
            return;
        }
        let rel;
        try {
            rel = decodeURIComponent(new URL(req.url, 'http://x').pathname);
        } catch (e) {
            res.writeHead(400).end();
            return;
        }
        if (rel.endsWith('/')) {
            rel += 'index.html';
        }
        const file = path.join(root, path.normalize(rel));
        if (file !== root && !file.startsWith(root + path.sep)) {
            res.writeHead(403).end();
            return;
        }
        let st;
        try {
            st = fs.statSync(file);
        } catch (e) {
            res.writeHead(404, {'Content-Type': 'text/plain'}).end('not found\n');
            return;
        }
        if (!st.isFile()) {
            res.writeHead(404).end();
            return;
        }
        const headers = {'Content-Type': TYPES[path.extname(file)] || 'application/octet-stream',
                         'Cache-Control': 'no-cache', 'X-Content-Type-Options': 'nosniff'};
        let body = file;
        if (/\bgzip\b/.test(req.headers['accept-encoding'] || '') && fs.existsSync(file + '.gz')) {
            body = file + '.gz';
            headers['Content-Encoding'] = 'gzip';
            headers.Vary = 'Accept-Encoding';
        }
        headers['Content-Length'] = fs.statSync(body).size;
        res.writeHead(200, headers);
        if (req.method === 'HEAD') {
            res.end();
        } else {
            fs.createReadStream(body).pipe(res);
        }
    });
    return new Promise((resolve, reject) => {
        server.once('error', reject);
        server.listen(port, host, () => {
            const addr = server.address();
            if (log) {
                console.log(`gfxlab playground: http://${host}:${addr.port}/  (Ctrl+C stops)`);
            }
            resolve({server, port: addr.port});
        });
    });
}

if (process.argv[1] === fileURLToPath(import.meta.url)) {
    const args = process.argv.slice(2);
    const build = process.env.GFX_WEB_BUILD ||
        path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../../build/web');
    const opts = {root: path.join(build, 'site')};
    for (let i = 0; i < args.length; i++) {
        if (args[i] === '--port') {
            opts.port = Number(args[++i]);
        } else if (args[i] === '--host') {
            opts.host = args[++i];
        } else {
            opts.root = args[i];
        }
    }
    if (!fs.existsSync(path.join(opts.root, 'index.html'))) {
        console.error(`serve: no site in ${opts.root}: build it first (sh web/tools/build.sh)`);
        process.exit(66);
    }
    serve(opts).catch((e) => {
        console.error(`serve: ${e.message}`);
        process.exit(69);
    });
}
