// Functions that run inside the page, the same in Chromium (Playwright's page.evaluate), Firefox
// and WebKit (drivers.ts): each takes one JSON argument and refers to nothing outside itself.

/** A figure in view as it stands once drawn, besides its picture (canvasPng reads that from `canvas`). */
export interface FigureShown {
  demo: string;
  error: string | null;
  frames: number;
  width: number;
  height: number;
  /** A selector of the figure's canvas. */
  canvas: string;
  /** Visible labels: text, anchor (the labelled point) and the drawn box, in CSS px from the canvas's top left. */
  labels: { text: string; x: number; y: number; box: [number, number, number, number] }[];
}

/** The demo names of the page's figures, in page order. */
export function figureNames(): string[] {
  return [...document.querySelectorAll<HTMLElement>('figure[data-demo]')].map((f) => f.dataset.demo ?? '');
}

/**
 * Test mode reports every visible demo drawn (<html data-ready="true">): what every test waits
 * for after opening a page, in Chromium by fixtures.ts waitReady, elsewhere by Engine.waitFor.
 */
export function isReady(): boolean {
  return document.documentElement.dataset.ready === 'true';
}

/**
 * Test mode: resolves once nothing of the runtime is scheduled for two animation frames in a row
 * (no render pass, idle task, figure to mount, image to load, awaited phase: debug.ts settled).
 * What a test waits for before it asserts that something did not happen.
 */
export async function settled({ timeoutMs = 20_000 }: { timeoutMs?: number } = {}): Promise<void> {
  if (!window.__gl) throw new Error('window.__gl missing: not in test mode?');
  await window.__gl.settled(timeoutMs);
}

/**
 * Waits until `n` animation frames have passed: where a test's point is "n frames pass and
 * nothing is drawn" and no hook tells what is scheduled (outside test mode).
 */
export async function animationFrames({ n }: { n: number }): Promise<void> {
  for (let frame = 0; frame < n; frame++) await new Promise((done) => requestAnimationFrame(done));
}

/**
 * Waits until the page's scroll position stood still over two animation frames: a scroll in
 * motion (a wheel's, which the browser animates) has ended. (scrollend would tell only when a
 * scroll was still under way, and not every engine has it.)
 */
export async function scrollAtRest(): Promise<void> {
  const t0 = performance.now();
  let at = [scrollX, scrollY].join();
  let still = 0;
  while (still < 2) {
    if (performance.now() - t0 > 10_000) throw new Error(`the page still scrolled after 10 s (at ${at})`);
    await new Promise((done) => requestAnimationFrame(done));
    const now = [scrollX, scrollY].join();
    still = now === at ? still + 1 : 0;
    at = now;
  }
}

/** The runtime path the page took (host/presenter.ts GlPath); null before any figure drew. */
export function glPath(): string | null {
  return window.__gl?.path ?? null;
}

/** What a canvas shows, as it leaves the page: a PNG (pixels.ts decodes it). */
export interface CanvasPng {
  width: number;
  height: number;
  /** A PNG data URL. */
  png: string;
  /** The frame was drawn in motion (host.ts); null outside test mode. */
  moving: boolean | null;
}

/**
 * The picture of a canvas (the HTML labels over it aside), copied into a 2D canvas and read back
 * as a PNG: the one way the tests read a canvas's pixels. `target`: the canvas or a selector of
 * it. `steps`: test mode first advances the page's animations by that many frames, and the
 * picture is read in the same task as the last of them landed.
 */
export async function canvasPng(target: HTMLCanvasElement | string, { steps = 0 }: { steps?: number } = {}): Promise<CanvasPng> {
  const canvas = typeof target === 'string' ? document.querySelector<HTMLCanvasElement>(target) : target;
  if (!canvas) throw new Error(`no canvas ${String(target)}`);
  if (steps > 0) await window.__gl!.step(steps);
  const copy = document.createElement('canvas');
  copy.width = canvas.width;
  copy.height = canvas.height;
  copy.getContext('2d')!.drawImage(canvas, 0, 0);
  const demo = canvas.closest<HTMLElement>('figure[data-demo]')?.dataset.demo;
  const moving = window.__gl?.stats().demos.find((d) => d.demo === demo)?.moving ?? null;
  return { width: canvas.width, height: canvas.height, png: copy.toDataURL('image/png'), moving };
}

/**
 * Scrolls figure `index` into view and waits for a frame beyond `after`; its state and labels
 * then (its picture: canvasPng of `canvas`, as shootFigure in shoot.ts reads both).
 */
export async function figureShown({ index, after }: { index: number; after: number }): Promise<FigureShown> {
  const figure = document.querySelectorAll<HTMLElement>('figure[data-demo]')[index]!;
  const canvas = figure.querySelector<HTMLCanvasElement>('canvas.demo-canvas')!;
  canvas.scrollIntoView({ block: 'center' });
  const t0 = performance.now();
  while (Number(figure.dataset.frames) <= after && figure.dataset.error === undefined) {
    if (performance.now() - t0 > 60_000) throw new Error(`${figure.dataset.demo}: no frame after ${after} in 60 s`);
    await new Promise((r) => setTimeout(r, 20));
  }
  // Whatever was scheduled with that frame (readouts, labels) has run after one more frame.
  await new Promise((r) => requestAnimationFrame(() => setTimeout(r, 0)));
  canvas.id ||= `engine-canvas-${index}`;
  const at = canvas.getBoundingClientRect();
  const labels = [...figure.querySelectorAll<HTMLElement>('.gl-label:not([hidden])')].map((label) => {
    const layer = label.offsetParent as HTMLElement;
    const origin = layer.getBoundingClientRect();
    const r = label.getBoundingClientRect();
    return {
      text: label.textContent ?? '',
      x: origin.left - at.left + label.offsetLeft,
      y: origin.top - at.top + label.offsetTop,
      box: [r.left - at.left, r.top - at.top, r.width, r.height] as [number, number, number, number],
    };
  });
  return {
    demo: figure.dataset.demo ?? '',
    error: figure.dataset.error ?? null,
    frames: Number(figure.dataset.frames),
    width: canvas.width,
    height: canvas.height,
    canvas: `#${CSS.escape(canvas.id)}`,
    labels,
  };
}

/** The frames each figure has drawn so far. */
export function frameCounts(): number[] {
  return [...document.querySelectorAll<HTMLElement>('figure[data-demo]')].map((f) => Number(f.dataset.frames));
}

/**
 * A selector for the first range slider of figure `index` and the key that moves it (left at
 * its maximum, else right); null when the figure has no slider.
 */
export function firstSlider({ index }: { index: number }): { selector: string; key: 'ArrowLeft' | 'ArrowRight' } | null {
  const figure = document.querySelectorAll<HTMLElement>('figure[data-demo]')[index]!;
  const range = figure.querySelector<HTMLInputElement>('input[type="range"]:not(:disabled)');
  if (!range || range.closest('[hidden]')) return null;
  range.id ||= `engine-slider-${index}`;
  range.scrollIntoView({ block: 'center' });
  return { selector: `#${CSS.escape(range.id)}`, key: Number(range.value) >= Number(range.max) ? 'ArrowLeft' : 'ArrowRight' };
}

/** Loses the shared WebGL context and gets it back (WEBGL_lose_context). */
export async function loseAndRestore(): Promise<{ losses: number; restores: number }> {
  await window.__gl!.loseContext();
  await window.__gl!.restoreContext();
  return { losses: window.__gl!.losses, restores: window.__gl!.restores };
}

/** gl.getError() of the shared context (0: NO_ERROR). */
export function glError(): number {
  return window.__gl?.glError() ?? 0;
}

/** What test mode recorded: script errors, console errors and warnings, CSP violations. */
export function pageErrors(): string[] {
  return [...(window.__pageErrors ?? ['window.__pageErrors missing: not in test mode?'])];
}

/**
 * MathML elements with the wrong number of children (what screen readers read, and what
 * Firefox reports as "Invalid markup"): mover, munder, mfrac, msub, msup, mroot take 2,
 * munderover and msubsup 3.
 */
export function mathmlProblems(): string[] {
  const arity: Record<string, number> = { mover: 2, munder: 2, mfrac: 2, msub: 2, msup: 2, mroot: 2, munderover: 3, msubsup: 3 };
  const problems: string[] = [];
  for (const [tag, n] of Object.entries(arity)) {
    for (const e of document.getElementsByTagNameNS('http://www.w3.org/1998/Math/MathML', tag)) {
      if (e.children.length !== n) problems.push(`<${tag}> with ${e.children.length} children: ${(e.closest('math')?.getAttribute('alttext') ?? e.textContent ?? '').slice(0, 60)}`);
    }
  }
  return problems;
}

/**
 * Moves every control of figure `id` away from its start: sliders, toggles, selects, radios, a
 * matrix cell; then presses each of its buttons once (a step, a move, a swap: the demo's own
 * state). Returns how many it changed.
 */
export function changeFigure({ id }: { id: string }): number {
  const f = document.getElementById(id)!;
  const fire = (el: Element, ...types: string[]) => { for (const t of types) el.dispatchEvent(new Event(t, { bubbles: true })); };
  let changed = 0;
  for (const range of f.querySelectorAll<HTMLInputElement>('.demo-slider input[type=range]')) {
    const min = Number(range.min), max = Number(range.max), step = Number(range.step) || 1;
    const v = min + Math.round(((max - min) * 0.37) / step) * step;
    range.value = String(v === Number(range.value) ? min : v);
    fire(range, 'input', 'change');
    changed++;
  }
  for (const box of f.querySelectorAll<HTMLInputElement>('.demo-toggle input[type=checkbox]')) {
    box.click();
    changed++;
  }
  for (const select of f.querySelectorAll<HTMLSelectElement>('.demo-select select')) {
    select.selectedIndex = (select.selectedIndex + 1) % select.options.length;
    fire(select, 'input', 'change');
    changed++;
  }
  const groups = new Set([...f.querySelectorAll<HTMLInputElement>('.demo-body input[type=radio]')].map((r) => r.name));
  for (const name of groups) {
    const radios = [...f.querySelectorAll<HTMLInputElement>(`input[type=radio][name="${name}"]`)];
    radios.find((r) => !r.checked && !r.disabled)?.click();
    changed++;
  }
  const cell = f.querySelector<HTMLInputElement>('.ch-editor input.ch-cell');
  if (cell) {
    cell.value = '0,5';
    fire(cell, 'input', 'change');
    changed++;
  }
  for (const button of f.querySelectorAll<HTMLButtonElement>('.demo-controls button.demo-button:not(.demo-reset):not(.demo-copy-link)')) {
    button.click();
    changed++;
  }
  return changed;
}

/**
 * What figure `id` shows besides its picture: the value of every control, and its whole text
 * (readouts, matrices, tables, labels) but not its line for screen readers, which speaks only
 * after the reader changed something.
 */
export function figureState({ id }: { id: string }): { values: string[]; text: string } {
  const f = document.getElementById(id)!;
  const values = [...f.querySelectorAll<HTMLInputElement | HTMLSelectElement>('.demo-controls input, .demo-controls select')]
    .map((e) => (e instanceof HTMLInputElement && (e.type === 'checkbox' || e.type === 'radio') ? String(e.checked) : e.value));
  const spoken = [...f.querySelectorAll<HTMLElement>('.demo-status')];
  for (const s of spoken) s.style.display = 'none';
  const text = f.innerText;
  for (const s of spoken) s.style.display = '';
  return { values, text };
}

/** From now on navigator.clipboard.writeText records what it is given in window.__copied (and succeeds). */
export function recordClipboard(): void {
  const w = window as unknown as { __copied: string[] };
  w.__copied = [];
  Object.defineProperty(navigator, 'clipboard', {
    value: { writeText: (text: string) => (w.__copied.push(text), Promise.resolve()) },
    configurable: true,
  });
}

/** What recordClipboard recorded last. */
export function lastCopied(): string | null {
  return (window as unknown as { __copied?: string[] }).__copied?.at(-1) ?? null;
}

/** The figure's quiet line under its picture ("Link kopiert.", …) and the link field's value when it shows one. */
export function linkLine({ id }: { id: string }): { text: string | null; field: string | null } {
  const f = document.getElementById(id)!;
  const line = f.querySelector<HTMLElement>('.demo-link-line');
  return { text: line?.textContent ?? null, field: line?.querySelector('input')?.value ?? null };
}

/** Waits until `count` exercises of the page have their forms (exercise-view.ts). */
export async function exercisesReady({ count }: { count: number }): Promise<number> {
  const t0 = performance.now();
  let n = 0;
  while ((n = document.querySelectorAll('aside[data-exercise-ready]').length) < count && performance.now() - t0 < 20_000) {
    await new Promise((r) => setTimeout(r, 50));
  }
  return n;
}

/** Types `texts` into the answer fields of exercise `name` as a reader would (value, then an input event). */
export function fillExercise({ name, texts }: { name: string; texts: string[] }): number {
  const fields = document.querySelectorAll<HTMLInputElement>(`aside[data-exercise="${name}"] input.exercise-field`);
  texts.forEach((text, i) => {
    const f = fields[i];
    if (!f) return;
    f.value = text;
    f.dispatchEvent(new Event('input', { bubbles: true }));
  });
  return fields.length;
}

/** The verdict shown on exercise `name` (data-status of its feedback) once there is one, and its text. */
export async function exerciseVerdict({ name }: { name: string }): Promise<{ status: string | null; text: string }> {
  const feedback = document.querySelector<HTMLElement>(`aside[data-exercise="${name}"] .exercise-feedback`);
  const t0 = performance.now();
  while (!feedback?.dataset.status && performance.now() - t0 < 5_000) await new Promise((r) => setTimeout(r, 50));
  return { status: feedback?.dataset.status ?? null, text: feedback?.textContent ?? '' };
}

/** Forgets the verdict of exercise `name`, so the next one can be waited for. */
export function clearVerdict({ name }: { name: string }): void {
  const feedback = document.querySelector<HTMLElement>(`aside[data-exercise="${name}"] .exercise-feedback`);
  if (feedback) delete feedback.dataset.status;
}

/** Scrolls figure `id` into view and waits for its first frame; true once it drew. */
export async function figureDrawn({ id }: { id: string }): Promise<boolean> {
  const figure = document.getElementById(id);
  figure?.scrollIntoView({ block: 'center' });
  const t0 = performance.now();
  while (Number(figure?.dataset.frames ?? 0) < 1 && performance.now() - t0 < 20_000) await new Promise((r) => setTimeout(r, 50));
  return Number(figure?.dataset.frames ?? 0) >= 1;
}

/** Waits until the search dialog is open (search.ts loads on first use); where the focus is then. */
export async function searchOpened(): Promise<{ open: boolean; focus: string }> {
  const t0 = performance.now();
  while (!document.querySelector<HTMLDialogElement>('dialog.search-dialog')?.open && performance.now() - t0 < 10_000) {
    await new Promise((r) => setTimeout(r, 50));
  }
  return { open: document.querySelector<HTMLDialogElement>('dialog.search-dialog')?.open ?? false, focus: document.activeElement?.id ?? '' };
}

/** Types `query` into the search field as a reader would and waits for its verdict; the hits shown. */
export async function searchFor({ query }: { query: string }): Promise<{ status: string; where: string[]; marks: string[]; hrefs: string[] }> {
  const input = document.querySelector<HTMLInputElement>('#search-input')!;
  const status = document.querySelector<HTMLElement>('#search-status')!;
  status.textContent = '';
  input.value = query;
  input.dispatchEvent(new Event('input', { bubbles: true }));
  const t0 = performance.now();
  while (!/Treffer/.test(status.textContent ?? '') && performance.now() - t0 < 10_000) await new Promise((r) => setTimeout(r, 50));
  // no helper function here: the driver sends this function's source alone
  return {
    status: status.textContent ?? '',
    where: [...document.querySelectorAll('.search-results .search-where')].map((e) => e.textContent ?? ''),
    marks: [...document.querySelectorAll('.search-results mark')].map((e) => e.textContent ?? ''),
    hrefs: [...document.querySelectorAll<HTMLAnchorElement>('.search-results a')].map((a) => a.href),
  };
}

/** Whether the search dialog is open and which element has the focus. */
export function searchState(): { open: boolean; focus: string } {
  return { open: document.querySelector<HTMLDialogElement>('dialog.search-dialog')?.open ?? false, focus: document.activeElement?.className ?? '' };
}

/** Follows the link `selector` a moment after returning (a driver's own click waits on the page it leaves). */
export function followLink({ selector }: { selector: string }): boolean {
  const link = document.querySelector<HTMLAnchorElement>(selector);
  setTimeout(() => link?.click(), 50);
  return link !== null;
}

/**
 * Scrolls the element `selector` to the middle of the screen and waits two frames: the text that
 * comes near is laid out then (content-visibility, site.css), and the page has come to rest
 * before a click aims at the element, as it has when a reader clicks what they see.
 */
export async function restingInView({ selector }: { selector: string }): Promise<void> {
  document.querySelector(selector)?.scrollIntoView({ block: 'center' });
  for (let frame = 0; frame < 2; frame++) await new Promise((done) => requestAnimationFrame(done));
}
