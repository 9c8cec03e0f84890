// A small static server for the playground (www/): the right MIME type for
// .wasm and a Content-Security-Policy that forbids inline script and eval
// (the page's own meta policy, plus framing protection).
// `node scripts/serve.mjs [--port 8000]` serves on 127.0.0.1; the browser
// tests import `serve` and listen on a free port.
import { createServer } from 'node:http';
import { readFileSync } from 'node:fs';
import { readFile, stat } from 'node:fs/promises';
import { extname, join, normalize, resolve, sep } from 'node:path';
import { fileURLToPath } from 'node:url';

const ROOT = resolve(fileURLToPath(new URL('../www/', import.meta.url)));

const TYPES = {
  '.html': 'text/html; charset=utf-8',
  '.js': 'text/javascript; charset=utf-8',
  '.mjs': 'text/javascript; charset=utf-8',
  '.css': 'text/css; charset=utf-8',
  '.json': 'application/json',
  '.wasm': 'application/wasm',
  '.svg': 'image/svg+xml',
  '.png': 'image/png',
  '.ico': 'image/x-icon',
  '.txt': 'text/plain; charset=utf-8',
};

// The page's policy is defined once, in the <meta> first in index.html's head,
// so it travels with the page to any static host. The header adds what a
// meta policy cannot carry: frame-ancestors (framing protection).
const META_CSP = /<meta http-equiv="Content-Security-Policy" content="([^"]+)">/;

/** The meta policy of the page at `root`; throws if the page has none. */
export function pagePolicy(root = ROOT) {
  const m = readFileSync(join(root, 'index.html'), 'utf8').match(META_CSP);
  if (!m) throw new Error(`${join(root, 'index.html')} has no Content-Security-Policy meta`);
  return m[1];
}

export const CSP = `${pagePolicy()}; frame-ancestors 'none'`;

export function serve({ port = 8000, host = '127.0.0.1', root = ROOT } = {}) {
  const server = createServer(async (req, res) => {
    try {
      const path = decodeURIComponent(new URL(req.url, 'http://x').pathname);
      let file = normalize(join(root, path));
      if (file !== root && !file.startsWith(root + sep)) throw new Error('outside root');
      if ((await stat(file)).isDirectory()) file = join(file, 'index.html');
      const body = await readFile(file);
      res.writeHead(200, {
        'Content-Type': TYPES[extname(file)] ?? 'application/octet-stream',
        'Content-Security-Policy': CSP,
        'X-Content-Type-Options': 'nosniff',
        'Cache-Control': 'no-store',
      });
      res.end(body);
    } catch {
      res.writeHead(404, { 'Content-Type': 'text/plain; charset=utf-8' });
      res.end('not found\n');
    }
  });
  return new Promise((ok, fail) => {
    server.once('error', fail);
    server.listen(port, host, () => ok(server));
  });
}

if (process.argv[1] && resolve(process.argv[1]) === fileURLToPath(import.meta.url)) {
  const i = process.argv.indexOf('--port');
  const port = i > 0 ? Number(process.argv[i + 1]) : 8000;
  if (!Number.isInteger(port) || port < 0 || port > 65535) {
    console.error(`--port: must be an integer in [0, 65535], got ${process.argv[i + 1]}`);
    process.exit(2);
  }
  serve({ port }).then(
    (s) => console.log(`Serving the playground at http://127.0.0.1:${s.address().port}/  (Ctrl-C stops)`),
    (e) => {
      console.error(`cannot serve on 127.0.0.1:${port}: ${e.message}`);
      process.exit(1);
    },
  );
}
