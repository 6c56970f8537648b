// Offline reading: registers the service worker the build wrote at the site root (sw.js, from
// src/site/build/service-worker.ts), which precaches the whole book on the first visit, and says
// when a new version is waiting for the one that controls the page: "Neue Version verfügbar – neu
// laden" (never on the first visit, whose worker is the first version). The new worker waits until
// the reader clicks; then it takes over and the page reloads, so old and new files never mix.
// Only in a production build and only where the browser has service workers (detected, never
// assumed); without them the site works as before, online. Once the registration has answered,
// <html data-offline> says how: "registered" or "unavailable" (what the offline tests wait for).
import './offline.css';
import { whenIdle } from '../gl';

export const updateText = 'Neue Version verfügbar – neu laden';

/** Registers the worker once the page has loaded and is idle (the figures in view come first). */
export function initOffline(doc: Document = document): void {
  if (!import.meta.env.PROD || !('serviceWorker' in navigator)) return;
  // The site root: the manifest lies there and every page links it (relative, so any sub-path works).
  const manifest = doc.querySelector<HTMLLinkElement>('link[rel="manifest"]');
  if (!manifest) return;
  const root = new URL('./', manifest.href);
  const start = (): void => {
    whenIdle(() => void register(doc, new URL('sw.js', root).href, root.href), 2000, 200);
  };
  if (doc.readyState === 'complete') start();
  else addEventListener('load', start, { once: true });
}

async function register(doc: Document, script: string, scope: string): Promise<void> {
  const { Workbox } = await import('workbox-window');
  const wb = new Workbox(script, { scope });
  let waiting = false;
  let reloading = false;
  const notice = updateNotice(doc, () => {
    if (reloading) return;
    reloading = true;
    if (!waiting) {
      location.reload();            // the new version already runs (another tab took it): just load it
      return;
    }
    wb.messageSkipWaiting();        // the waiting worker takes over; 'controlling' reloads the page
    setTimeout(() => location.reload(), 5000);    // should it never take over, reload anyway
  });
  wb.addEventListener('waiting', () => {
    // Only a worker newer than the page's controller waits for a reason. Without a controller it
    // is the first installation, which passes the waiting slot on its way to active: Firefox
    // answers the register() of a page opened during the install the start page began only once
    // that install has ended, with the worker still there, and Workbox reports it as waiting.
    if (!navigator.serviceWorker.controller) return;
    waiting = true;
    notice.show();
  });
  wb.addEventListener('controlling', (event) => {
    if (reloading) {
      location.reload();
    } else if (event.isUpdate) {
      // Another tab let the new version take over: nothing waits any more, this page is the old one.
      waiting = false;
      notice.show();
    }
  });
  try {
    await wb.register({ immediate: true });
    doc.documentElement.dataset.offline = 'registered';
  } catch (error) {
    // e.g. storage switched off: the site works online as before
    console.info('Offline-Lesen nicht verfügbar:', error);
    doc.documentElement.dataset.offline = 'unavailable';
  }
}

/** The notice: a live region from the start (so its content is announced), a button in it when needed. */
function updateNotice(doc: Document, onClick: () => void): { show(): void } {
  const region = doc.createElement('div');
  region.className = 'update-notice';
  region.setAttribute('role', 'status');
  doc.body.append(region);
  return {
    show() {
      if (region.firstChild) return;
      const button = doc.createElement('button');
      button.type = 'button';
      button.textContent = updateText;
      button.addEventListener('click', onClick);
      region.append(button);
    },
  };
}
