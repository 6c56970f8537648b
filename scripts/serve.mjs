// Minimal static server for the built site, used by the e2e tests, the benchmarks and serve-site.mts.
// Serves dist/ under a sub-path (default /lehrbuch/) the way an offline host would,
// and sends a strict Content-Security-Policy so the tests prove the pages need nothing else.
// Text files go out gzip-compressed when the browser asks for it, as every common static host
// (GitHub Pages, Netlify, nginx with gzip on) sends them, so the benchmarks time what a reader loads.
import { createServer } from 'node:http';
import { gzipSync } from 'node:zlib';
import { readFile, stat } from 'node:fs/promises';
import { extname, join, normalize, resolve } from 'node:path';

const args = Object.fromEntries(
  process.argv.slice(2).map((a) => a.replace(/^--/, '').split('=')).map(([k, v]) => [k, v ?? 'true']),
);
const port = Number(args.port ?? 4400);
const base = (args.base ?? '/lehrbuch/').replace(/\/?$/, '/');
const dir = resolve(args.dir ?? 'dist');
// --log: one line per answer that is not a success ("404 /lehrbuch/x.png"), for test drivers that see no network.
const logFailures = args.log === 'true';

const types = {
  '.html': 'text/html; charset=utf-8', '.js': 'text/javascript', '.css': 'text/css',
  '.json': 'application/json', '.png': 'image/png', '.jpg': 'image/jpeg', '.svg': 'image/svg+xml',
  '.woff2': 'font/woff2', '.woff': 'font/woff', '.ttf': 'font/ttf', '.vert': 'text/plain; charset=utf-8',
  '.frag': 'text/plain; charset=utf-8', '.ico': 'image/x-icon', '.txt': 'text/plain; charset=utf-8',
  '.webmanifest': 'application/manifest+json',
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
  let path = normalize(decodeURIComponent(url.pathname.slice(base.length)));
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
    res.writeHead(404, { 'content-type': 'text/plain' }).end(`not found: ${url.pathname}`);
  }
}).listen(port, '127.0.0.1', () => {
  console.log(`serving ${dir} at http://127.0.0.1:${port}${base}`);
});
