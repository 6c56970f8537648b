// The first visit with a second page opened while the service worker still installs, for every
// engine (tests/e2e/offline.e2e.ts in Chromium, engines/offline.e2e.ts in Firefox and WebKit):
// the start page registers the worker, the reader follows a chapter link before its precache is
// complete, and the chapter must not say "Neue Version verfügbar" (there is no older version).
//
// So that the second page asks for its registration while the install still runs, however fast
// the machine, a proxy in front of the test's server holds back one precached file until the test
// lets it go: the install cannot finish before.
import { createServer, request } from 'node:http';
import type { AddressInfo } from 'node:net';

/** The file whose answer is held back: precached, but loaded by neither page (only by an open search). */
export const heldFile = 'suche/index.json';

export interface HeldServer {
  /** The site's root through the proxy (a new origin: no worker, no caches yet). */
  readonly base: string;
  /** Resolves once the held file has been asked for: the worker's install is under way. */
  readonly requested: Promise<void>;
  /** Lets the held answer (and every later one for that file) go through. */
  release(): void;
  close(): void;
}

/** A proxy to `upstream` (a site root, e.g. from serveSite) that holds back the answer for `heldFile`. */
export async function holdBack(upstream: string): Promise<HeldServer> {
  const target = new URL(upstream);
  const heldPath = `${target.pathname}${heldFile}`;
  let release!: () => void;
  const released = new Promise<void>((r) => (release = r));
  let requested!: () => void;
  const asked = new Promise<void>((r) => (requested = r));
  const server = createServer((incoming, answer) => {
    const forward = (): void => {
      const out = request({ host: target.hostname, port: target.port, path: incoming.url, method: incoming.method, headers: incoming.headers }, (reply) => {
        answer.writeHead(reply.statusCode ?? 502, reply.headers);
        reply.pipe(answer);
      });
      out.on('error', () => answer.destroy());
      incoming.pipe(out);
    };
    if (new URL(incoming.url ?? '/', target).pathname === heldPath) {
      requested();
      void released.then(forward);
    } else {
      forward();
    }
  });
  await new Promise<void>((r) => server.listen(0, '127.0.0.1', r));
  const { port } = server.address() as AddressInfo;
  return {
    base: `http://127.0.0.1:${port}${target.pathname}`,
    requested: asked,
    release,
    close: () => {
      release();
      server.closeAllConnections();
      server.close();
    },
  };
}

// In the page (Playwright's page.evaluate and drivers.ts Engine.run): each refers to nothing outside itself.

/** The page has asked for its registration: offline.ts puts the notice's live region in just before it calls register(). */
export function registering(): boolean {
  return document.querySelector('.update-notice') !== null;
}

/**
 * Starts a record of what the page sees of the registration: each worker's state change and the
 * change of controller, with the registration's slots at that moment (read by `settledFirstInstall`).
 */
export async function recordRegistration(): Promise<string> {
  const registration = await navigator.serviceWorker.getRegistration();
  if (!registration) throw new Error('no registration: the start page did not register the worker');
  const trace: string[] = [];
  (window as unknown as { __registrationTrace: string[] }).__registrationTrace = trace;
  const slots = (): string => ['installing', 'waiting', 'active']
    .map((slot) => `${slot} ${registration[slot as 'installing' | 'waiting' | 'active']?.state ?? '–'}`)
    .concat(`controller ${navigator.serviceWorker.controller?.state ?? '–'}`, `data-offline ${document.documentElement.dataset.offline ?? '–'}`)
    .join(', ');
  const watched = new Set<ServiceWorker>();
  const watch = (worker: ServiceWorker | null): void => {
    if (!worker || watched.has(worker)) return;
    watched.add(worker);
    worker.addEventListener('statechange', () => trace.push(`${worker.state}: ${slots()}`));
  };
  for (const worker of [registration.installing, registration.waiting, registration.active]) watch(worker);
  registration.addEventListener('updatefound', () => {
    trace.push(`updatefound: ${slots()}`);
    watch(registration.installing);
  });
  navigator.serviceWorker.addEventListener('controllerchange', () => trace.push(`controllerchange: ${slots()}`));
  // When the page's own register() answered (offline.ts sets <html data-offline> then), and what it found.
  new MutationObserver(() => trace.push(`register() answered: ${slots()}`))
    .observe(document.documentElement, { attributes: true, attributeFilter: ['data-offline'] });
  return slots();
}

/**
 * Waits until the worker is active and controls the page, and the page's own registration has
 * answered (<html data-offline>, set after Workbox has reported a worker waiting at registration):
 * after that no notice can come from this installation, since nothing waits any more. Returns the
 * notice's text (if any) and what the page saw.
 */
export async function settledFirstInstall(): Promise<{ notice: string | null; controller: string | null; waiting: boolean; offline: string; trace: string[] }> {
  const trace = (window as unknown as { __registrationTrace?: string[] }).__registrationTrace ?? [];
  const everything = (async () => {
    const registration = await navigator.serviceWorker.ready;
    if (!navigator.serviceWorker.controller) {
      await new Promise((r) => navigator.serviceWorker.addEventListener('controllerchange', r, { once: true }));
    }
    const root = document.documentElement;
    if (!root.dataset.offline) {
      await new Promise<void>((r) => {
        new MutationObserver((_, observer) => {
          if (!root.dataset.offline) return;
          observer.disconnect();
          r();
        }).observe(root, { attributes: true, attributeFilter: ['data-offline'] });
      });
    }
    return registration;
  })();
  // A guard, not a wait: WebKit's driver gives a script 60 s, and then says nothing of where it stood.
  const limit = new Promise<null>((r) => setTimeout(() => r(null), 50_000));
  const registration = await Promise.race([everything, limit]);
  if (!registration) throw new Error(`not settled in 50 s: data-offline ${document.documentElement.dataset.offline ?? '–'}; ${trace.join(' | ')}`);
  return {
    notice: document.querySelector('.update-notice button')?.textContent ?? null,
    controller: navigator.serviceWorker.controller?.scriptURL ?? null,
    waiting: registration.waiting !== null,
    offline: document.documentElement.dataset.offline ?? '',
    trace,
  };
}

/** The precached files in the page's caches (the install wrote them all). */
export async function cachedCount(): Promise<number> {
  let n = 0;
  for (const name of await caches.keys()) n += (await (await caches.open(name)).keys()).length;
  return n;
}
