// Minimal static server for the built site: `npm start` (via `npm run serve`, at / on port 4173),
// the e2e tests, the benchmarks and serve-site.mts (under a sub-path, default /lehrbuch/, the way an offline host would).
// It answers as a static host does: a file as it is, 404 for what does not exist (no page stands
// in for a missing one). It sends a strict Content-Security-Policy so the tests prove the pages need nothing else.
// Text files go out gzip-compressed when the browser asks for it, as every common static host
// (GitHub Pages, Netlify, nginx with gzip on) sends them, so the benchmarks time what a reader loads.
//
//   node scripts/serve.mjs [--port=4400] [--base=/lehrbuch/] [--dir=dist] [--log]
//
// An option given twice counts the last time (`npm run serve -- --port=4174` moves `npm start`'s server).
import { createServer } from 'node:http';
import { gzipSync } from 'node:zlib';
import { existsSync } from 'node:fs';
import { readFile, stat } from 'node:fs/promises';
import { extname, join, normalize, resolve } from 'node:path';
import { parseArgs } from 'node:util';

const options = {
  port: { type: 'string', default: '4400' },
  base: { type: 'string', default: '/lehrbuch/' },
  dir: { type: 'string', default: 'dist' },
  // one line per answer that is not a success ("404 /lehrbuch/x.png"), for test drivers that see no network
  log: { type: 'boolean', default: false },
};
let args;
try {
  ({ values: args } = parseArgs({ options }));
} catch (e) {
  console.error(`serve: ${e.message}; options: --port=<n> --base=<path> --dir=<built site> --log`);
  process.exit(2);
}
const port = Number(args.port);
if (!Number.isInteger(port) || port < 0 || port > 65535) {
  console.error(`serve: --port=${args.port} is not a port (0-65535)`);
  process.exit(2);
}
const base = args.base.replace(/\/?$/, '/');
const dir = resolve(args.dir);
const logFailures = args.log;
if (!existsSync(join(dir, 'index.html'))) {
  console.error(`serve: ${dir} holds no built site (no index.html); build it first: npm run build`);
  process.exit(2);
}

const types = {
  '.html': 'text/html; charset=utf-8', '.js': 'text/javascript', '.css': 'text/css',
  '.json': 'application/json', '.png': 'image/png', '.jpg': 'image/jpeg', '.svg': 'image/svg+xml',
  '.woff2': 'font/woff2', '.woff': 'font/woff', '.ttf': 'font/ttf', '.vert': 'text/plain; charset=utf-8',
  '.frag': 'text/plain; charset=utf-8', '.ico': 'image/x-icon', '.txt': 'text/plain; charset=utf-8',
  '.webmanifest': 'application/manifest+json', '.pdf': 'application/pdf',
};
const compressible = new Set(['.html', '.js', '.css', '.json', '.svg', '.vert', '.frag', '.txt', '.webmanifest']);
const gzipped = new Map();   // file -> { mtimeMs, body }: each file is compressed once per change

async function gzipOf(file, body) {
  const { mtimeMs } = await stat(file);
  const cached = gzipped.get(file);
  if (cached?.mtimeMs === mtimeMs) return cached.body;
  const compressed = gzipSync(body);
  gzipped.set(file, { mtimeMs, body: compressed });
  return compressed;
}

const csp = "default-src 'self'; script-src 'self'; style-src 'self' 'unsafe-inline'; img-src 'self' data: blob:; font-src 'self' data:; connect-src 'self'; object-src 'none'; base-uri 'self'";

createServer(async (req, res) => {
  const url = new URL(req.url ?? '/', 'http://localhost');
  if (!url.pathname.startsWith(base)) {
    if (logFailures) console.log(`302 ${url.pathname}`);   // outside the site: a request the site should not make
    res.writeHead(302, { location: base }).end();
    return;
  }
  let path;
  try {
    path = normalize(decodeURIComponent(url.pathname.slice(base.length)));
  } catch {
    path = '..';      // not a decodable address (%E0%A4%A)
  }
  if (path.startsWith('..')) {
    if (logFailures) console.log(`400 ${url.pathname}`);
    res.writeHead(400).end();
    return;
  }
  let file = join(dir, path);
  try {
    if ((await stat(file)).isDirectory()) file = join(file, 'index.html');
    let body = await readFile(file);
    const headers = {
      'content-type': types[extname(file)] ?? 'application/octet-stream',
      'content-security-policy': csp,
      'cache-control': 'no-store',
      vary: 'accept-encoding',
    };
    if (compressible.has(extname(file)) && /\bgzip\b/.test(req.headers['accept-encoding'] ?? '')) {
      body = await gzipOf(file, body);
      headers['content-encoding'] = 'gzip';
    }
    res.writeHead(200, headers);
    res.end(body);
  } catch {
    if (logFailures) console.log(`404 ${url.pathname}`);
    res.writeHead(404, { 'content-type': 'text/plain; charset=utf-8', 'cache-control': 'no-store' }).end(`not found: ${url.pathname}`);
  }
}).on('error', (e) => {
  // the one failure a reader meets: another server (an earlier `npm start`?) holds the port
  console.error(e.code === 'EADDRINUSE' ? `serve: port ${port} is in use; choose another with --port=<n> (npm run serve -- --port=<n>)` : `serve: ${e.message}`);
  process.exit(1);
}).listen(port, '127.0.0.1', () => {
  console.log(`serving ${dir} at http://127.0.0.1:${port}${base}`);
});
