// Browser side of the page shell: colour-scheme toggle, table-of-contents highlight, the reading
// place and exercise progress, and print snapshots of the live figures. Everything else on the page was built at build time.
import './math.css';
import './site.css';
import { beforeSnapshotEvent, whenIdle } from '../gl';
import { initProgress } from './progress';
import { initReadingPlace, rememberSection } from './reading-place';
import { forgetEvent, readStored, writeStored } from './storage';

type Theme = 'auto' | 'light' | 'dark';

const themeKey = 'theme';        // stored as lehrbuch-theme, as before (storage.ts)
const themeLabels: Record<Theme, string> = { auto: 'automatisch', light: 'hell', dark: 'dunkel' };
// The visible word is part of the accessible name (WCAG 2.5.3); the sign beside it is decoration.
const themeWord: Record<Theme, string> = { auto: 'Auto', light: 'Hell', dark: 'Dunkel' };
const themeSign: Record<Theme, string> = { auto: '◐', light: '☀', dark: '☾' };
const nextTheme: Record<Theme, Theme> = { auto: 'light', light: 'dark', dark: 'auto' };

/** Wire up the page shell. Safe to call on every page, once. */
export function initSiteUi(doc: Document = document): void {
  initTheme(doc);
  initSearch(doc);
  initTocHighlight(doc, (link) => rememberSection(doc, link));
  initReadingPlace(doc);
  initProgress(doc);
  initTocCollapse(doc);
  initPrintSnapshots(doc);
  initScrollableRegions(doc);
  openTargetDisclosure(doc);
  holdAnchorTarget(doc);
}

/**
 * The search button and its key `/`: the search itself (search.ts, its index and MiniSearch)
 * loads only when the reader first opens it.
 */
function initSearch(doc: Document): void {
  const button = doc.querySelector<HTMLButtonElement>('.search-open');
  if (!button) return;
  button.classList.remove('awaits-script');
  const open = (): void => {
    const opener = doc.activeElement instanceof HTMLElement ? doc.activeElement : button;
    import('./search').then((search) => search.openSearch(doc, opener), () => {
      button.title = 'Die Suche konnte nicht geladen werden.';
    });
  };
  button.addEventListener('click', open);
  doc.addEventListener('keydown', (event) => {
    if (event.key !== '/' || event.ctrlKey || event.metaKey || event.altKey || event.defaultPrevented) return;
    const target = event.target as HTMLElement | null;
    if (target?.closest('input, textarea, select, [contenteditable]:not([contenteditable="false"]), dialog[open]')) return;
    event.preventDefault();
    open();
  });
}

/**
 * A link may lead into a closed disclosure (a line of the Gouraud shaders in 1.9): open every
 * <details> around the target, on load and on every change of the address's fragment, and
 * scroll to it. (Chromium opens them by itself; Firefox and WebKit do not.)
 */
function openTargetDisclosure(doc: Document): void {
  const win = doc.defaultView;
  if (!win) return;
  const open = (scroll: boolean): void => {
    let target: HTMLElement | null = null;
    try {
      target = win.location.hash.length > 1 ? doc.getElementById(decodeURIComponent(win.location.hash.slice(1))) : null;
    } catch {
      return;   // a broken escape in the address: no target
    }
    let opened = false;
    for (let d = target?.closest('details'); d; d = d.parentElement?.closest('details')) {
      if (!d.open) {
        d.open = true;
        opened = true;
      }
    }
    if (opened && scroll) target!.scrollIntoView({ block: 'start' });
  };
  open(false);
  win.addEventListener('hashchange', () => open(true));
}

/**
 * Opening a link to a section or figure, the browser scrolls to it at once; then the figures
 * above it mount and grow (their controls), and the target moves out of view. Scroll anchoring
 * does not hold it (WebKit has none; Chromium's anchor is often a figure's kept place, which the
 * mounting demo replaces): so the page keeps the target at the top until the reader scrolls,
 * types or clicks, or ten seconds have passed. A scroll the hold did not make (the scroll bar
 * dragged, which sends no input event; a script) ends it too: the target is no longer where the
 * hold put it.
 */
function holdAnchorTarget(doc: Document): void {
  const win = doc.defaultView;
  if (!win || typeof ResizeObserver !== 'function') return;
  let target: HTMLElement | null = null;
  try {
    target = win.location.hash.length > 1 ? doc.getElementById(decodeURIComponent(win.location.hash.slice(1))) : null;
  } catch {
    return;   // a broken escape in the address: no target
  }
  const main = doc.querySelector('main');
  if (!target || !main) return;
  const inputs = ['wheel', 'touchstart', 'keydown', 'pointerdown'] as const;
  let heldTop: number | null = null;   // where the hold last put the target, px from the top of the screen
  const observer = new ResizeObserver(() => {
    target.scrollIntoView({ block: 'start' });
    heldTop = target.getBoundingClientRect().top;
  });
  // A scroll event comes in the frame after the scroll; the hold's own scrolls left the target
  // at heldTop, and a change of size in main is held again (above) before that event comes.
  const scrolled = (): void => {
    if (heldTop !== null && Math.abs(target.getBoundingClientRect().top - heldTop) > 2) stop();
  };
  const stop = (): void => {
    observer.disconnect();
    win.removeEventListener('scroll', scrolled);
    for (const type of inputs) win.removeEventListener(type, stop, true);
  };
  for (const type of inputs) win.addEventListener(type, stop, { capture: true, passive: true });
  win.addEventListener('scroll', scrolled, { passive: true });
  win.setTimeout(stop, 10_000);
  observer.observe(main);
}

/**
 * Wide formulas, tables and code scroll sideways on narrow screens; make those reachable by
 * keyboard. Measured when the browser has laid them out (ResizeObserver), in the next animation
 * frame: never by forcing a layout of the whole page before its first paint. A formula far from
 * the screen is not laid out at all (content-visibility, site.css), so it is laid out for its
 * measurement, a few at a time in idle time: a keyboard reader can reach it before it is near.
 */
function initScrollableRegions(doc: Document): void {
  const regions = [...doc.querySelectorAll<HTMLElement>('main .equation, main table, main pre')];
  const update = (el: Element): void => {
    const scrolls = el.scrollWidth > el.clientWidth;
    if (scrolls && !el.hasAttribute('tabindex')) el.setAttribute('tabindex', '0');
    else if (!scrolls && el.getAttribute('tabindex') === '0') el.removeAttribute('tabindex');
  };
  if (typeof ResizeObserver !== 'function') {
    requestAnimationFrame(() => regions.forEach(update));
    return;
  }
  const notLaidOut = new Set<Element>();
  const measureNotLaidOut = (timeLeft: () => number): void => {
    for (const el of notLaidOut) {   // at least one each time, also when idle time never came
      notLaidOut.delete(el);
      el.firstElementChild?.getBoundingClientRect();   // lays out this one formula
      update(el);
      if (timeLeft() <= 0) break;
    }
    if (notLaidOut.size > 0) whenIdle(measureNotLaidOut, 1000);
  };
  const measure = (el: Element): void => {
    const content = el.firstElementChild;
    // not laid out yet, and not for being in a closed disclosure: far from the screen
    const far = typeof content?.checkVisibility === 'function' && !content.checkVisibility({ contentVisibilityAuto: true }) && !el.closest('details:not([open])');
    if (!far) {
      update(el);
      return;
    }
    if (notLaidOut.size === 0) whenIdle(measureNotLaidOut, 1000);
    notLaidOut.add(el);
  };
  // The box and its content: the box changes with the window, the content (a formula as wide as
  // it is, math.css) when the math font arrives. (Asking document.fonts.ready here would itself
  // force a layout.)
  const regionOf = new Map<Element, Element>();
  for (const el of regions) for (const part of [el, el.firstElementChild]) if (part) regionOf.set(part, el);
  const changed = new Set<Element>();
  const observer = new ResizeObserver((entries) => {
    // measured in the next frame, not in the callback, which must not cause more layout
    if (changed.size === 0) requestAnimationFrame(() => { changed.forEach(measure); changed.clear(); });
    for (const e of entries) changed.add(regionOf.get(e.target)!);
  });
  for (const part of regionOf.keys()) observer.observe(part);
}

function storedTheme(): Theme {
  const value = readStored(themeKey);
  return value === 'light' || value === 'dark' ? value : 'auto';
}

function applyTheme(doc: Document, theme: Theme): void {
  if (theme === 'auto') delete doc.documentElement.dataset.theme;
  else doc.documentElement.dataset.theme = theme;
}

function initTheme(doc: Document): void {
  let theme = storedTheme();
  applyTheme(doc, theme);
  const button = doc.querySelector<HTMLButtonElement>('.theme-toggle');
  if (!button) return;
  const label = (): void => {
    const sign = doc.createElement('span');
    sign.setAttribute('aria-hidden', 'true');
    sign.textContent = `${themeSign[theme]} `;
    button.replaceChildren(sign, themeWord[theme]);
    button.setAttribute('aria-label', `Farbschema: ${themeWord[theme]}`);
    button.title = `Farbschema: ${themeLabels[theme]} – umschalten auf ${themeLabels[nextTheme[theme]]}`;
  };
  label();
  button.classList.remove('awaits-script');
  button.addEventListener('click', () => {
    theme = nextTheme[theme];
    applyTheme(doc, theme);
    writeStored(themeKey, theme === 'auto' ? null : theme);   // refused: the choice lasts for this page only
    label();
  });
  doc.defaultView?.addEventListener(forgetEvent, () => {
    theme = 'auto';
    applyTheme(doc, theme);
    label();
  });
}

/**
 * On narrow screens the TOC sits above the text and stays collapsed so the text comes first
 * (the page is sent with it collapsed: opening it there would push the text down after the
 * first paint); on wide screens it stands open beside the text.
 */
function initTocCollapse(doc: Document): void {
  const details = doc.querySelector<HTMLDetailsElement>('.toc-details');
  const wide = doc.defaultView?.matchMedia('(min-width: 72rem)');
  if (!details || !wide) return;
  details.open = wide.matches;
  wide.addEventListener('change', () => { details.open = wide.matches; });
}

/**
 * Mark the TOC link of the section being read with aria-current="location"; `onChange` hears of
 * it (undefined above the first section), once the page has been laid out and then at each change.
 */
function initTocHighlight(doc: Document, onChange: (link: HTMLAnchorElement | undefined) => void): void {
  const links = new Map<string, HTMLAnchorElement>();
  for (const a of doc.querySelectorAll<HTMLAnchorElement>('.toc a[href^="#"]')) links.set(a.hash.slice(1), a);
  const sections = [...doc.querySelectorAll<HTMLElement>('.chapter-text section[id]')].filter((s) => links.has(s.id));
  if (sections.length === 0 || typeof IntersectionObserver === 'undefined') return;
  const visible = new Set<HTMLElement>();
  let current: HTMLAnchorElement | undefined;
  let first = true;      // the first report: the place on opening the page, even above every section
  const update = (): void => {
    // the innermost, last-starting section among those on screen
    let best: HTMLElement | undefined;
    for (const s of sections) if (visible.has(s)) best = s;
    const link = best ? links.get(best.id) : undefined;
    if (link === current && !first) return;
    first = false;
    current?.removeAttribute('aria-current');
    link?.setAttribute('aria-current', 'location');
    current = link;
    onChange(link);
  };
  const observer = new IntersectionObserver((entries) => {
    for (const e of entries) {
      if (e.isIntersecting) visible.add(e.target as HTMLElement);
      else visible.delete(e.target as HTMLElement);
    }
    update();
  }, { rootMargin: '0px 0px -60% 0px' });
  for (const s of sections) observer.observe(s);
}

/** Before printing, each figure's canvas is copied into an image so the print shows the current picture. */
function initPrintSnapshots(doc: Document): void {
  const win = doc.defaultView;
  if (!win) return;
  win.addEventListener('beforeprint', () => {
    win.dispatchEvent(new Event(beforeSnapshotEvent));   // demos never drawn draw now
    for (const figure of doc.querySelectorAll<HTMLElement>('figure.demo')) {
      const canvas = figure.querySelector('canvas');
      // a second beforeprint before afterprint (page.pdf sends one of its own) keeps the first picture
      if (!canvas || canvas.width === 0 || figure.classList.contains('has-snapshot')) continue;
      let url: string;
      try {
        url = canvas.toDataURL('image/png');
      } catch {
        continue; // nothing to copy: the canvas prints as it is
      }
      const img = doc.createElement('img');
      img.className = 'print-snapshot';
      img.alt = canvas.getAttribute('aria-label') ?? '';
      img.src = url;
      canvas.after(img);
      figure.classList.add('has-snapshot');
    }
  });
  win.addEventListener('afterprint', () => {
    for (const img of doc.querySelectorAll('img.print-snapshot')) img.remove();
    for (const f of doc.querySelectorAll('figure.has-snapshot')) f.classList.remove('has-snapshot');
  });
}
