// @vitest-environment happy-dom
// mountFigures on the stand-in browser of the host tests: which figure mounts when (after the
// first paint and the worker's GPU link, near the reader first, one per task; far ones only when
// the reader comes near, their modules loaded in idle time; in test mode all of them), what a
// figure shows when its demo is unknown or fails to load, printing, test mode's ready holds, and
// dispose.
import { afterEach, beforeEach, describe, expect, test, vi } from 'vitest';
import type { DemoModule } from '../../../src/gl/demo';
import { Browser, settle } from './browser';

type Host = typeof import('../../../src/gl/host')['host'];
type MountFigures = typeof import('../../../src/gl/mount')['mountFigures'];

let browser: Browser;
let idle: (() => void)[];
let workerLinked: () => void;

/** Runs the idle tasks due now; returns how many ran. */
function runIdle(): number {
  const due = idle;
  idle = [];
  for (const task of due) task();
  return due.length;
}

/** A page with a figure per name, in this order. */
function page(...names: string[]): HTMLElement[] {
  return names.map((name) => {
    const figure = document.createElement('figure');
    figure.dataset.demo = name;
    figure.append(document.createElement('figcaption'));
    document.body.append(figure);
    return figure;
  });
}

/** Demo modules that record their loads and mounts; a name listed in `failing` fails to load. */
function modules(names: string[], failing: string[] = []) {
  const loads: string[] = [], mounts: string[] = [], disposed: string[] = [];
  const loaders: Record<string, () => Promise<DemoModule>> = {};
  for (const name of names) {
    loaders[name] = () => {
      loads.push(name);
      if (failing.includes(name)) return Promise.reject(new Error(`kein Netz für ${name}`));
      const module = {
        header: { aspect: 2, shaders: {} },
        shaders: [],
        mount(figure: HTMLElement) {
          mounts.push(name);
          figure.append(Object.assign(document.createElement('div'), { className: 'demo-body' }));
          return () => disposed.push(name);
        },
      };
      return Promise.resolve(module as unknown as DemoModule);
    };
  }
  return { loaders, loads, mounts, disposed };
}

async function load(search: string): Promise<{ host: Host; mountFigures: MountFigures }> {
  history.replaceState(null, '', `/${search}`);
  vi.resetModules();
  browser = new Browser();
  browser.install();
  idle = [];
  vi.stubGlobal('requestIdleCallback', (task: (deadline: { timeRemaining(): number }) => void) => idle.push(() => task({ timeRemaining: () => 50 })));
  vi.stubGlobal('PerformanceObserver', undefined);   // first paint: after the first frame
  const linked = new Promise<void>((resolve) => (workerLinked = resolve));
  vi.doMock('../../../src/gl/warmup', () => ({ gpuWarmedUp: () => linked, gpuQuiet: () => new Promise(() => {}) }));
  const { host } = await import('../../../src/gl/host');
  const { mountFigures } = await import('../../../src/gl/mount');
  return { host, mountFigures };
}

/** The page is painted and the worker has linked the GPU process. */
async function shown(): Promise<void> {
  await browser.frames();
  workerLinked();
  await settle();
}

afterEach(() => {
  vi.doUnmock('../../../src/gl/warmup');
  vi.unstubAllGlobals();
  vi.restoreAllMocks();
  document.body.replaceChildren();
  history.replaceState(null, '', '/');
});

describe('outside test mode', () => {
  let host: Host, mountFigures: MountFigures;
  beforeEach(async () => ({ host, mountFigures } = await load('')));

  test('after the first paint and the worker\'s link, the figures near the reader mount, one per task; a far one only when the reader comes near', async () => {
    const [far, nearA, nearB] = page('ch/far', 'ch/a', 'ch/b');
    const m = modules(['ch/far', 'ch/a', 'ch/b']);
    const linkAhead = vi.spyOn(host, 'linkAhead');
    mountFigures(document.body, m.loaders);
    browser.within([[far!, false], [nearA!, true], [nearB!, true]]);
    await settle();
    expect(m.mounts, 'nothing before the page is painted and linked').toEqual([]);
    await browser.frames();
    await settle();
    expect(m.mounts, 'painted, but the worker has not linked the GPU process yet').toEqual([]);
    workerLinked();
    await settle();
    expect(m.mounts, 'one per task').toEqual(['ch/a']);
    await settle();
    expect(m.mounts).toEqual(['ch/a', 'ch/b']);
    expect(linkAhead).toHaveBeenCalledTimes(2);
    expect(m.loads).toEqual(['ch/a', 'ch/b']);
    expect(runIdle(), 'the far figure\'s module loads in idle time').toBe(1);
    await settle();
    expect(m.loads).toEqual(['ch/a', 'ch/b', 'ch/far']);
    expect(m.mounts, 'but it does not mount').toEqual(['ch/a', 'ch/b']);
    expect(runIdle()).toBe(0);
    browser.within([[far!, true]]);
    await settle();
    expect(m.mounts).toEqual(['ch/a', 'ch/b', 'ch/far']);
    expect(m.loads, 'each module loaded once').toHaveLength(3);
  });

  test('the reader jumps: the figures near where the reader is now mount first', async () => {
    const figures = page('ch/1', 'ch/2', 'ch/3', 'ch/4');
    const m = modules(['ch/1', 'ch/2', 'ch/3', 'ch/4']);
    mountFigures(document.body, m.loaders);
    browser.within(figures.map((f, i) => [f, i === 0]));
    browser.within([[figures[0]!, false], [figures[3]!, true]]);    // a link took the reader down before anything mounted
    await shown();
    await settle();
    expect(m.mounts).toEqual(['ch/4']);
  });

  test('an unknown demo and a module that fails to load each show a message in their figure, the others mount', async () => {
    const [unknown, failing, fine] = page('ch/gibt-es-nicht', 'ch/kaputt', 'ch/gut');
    const m = modules(['ch/kaputt', 'ch/gut'], ['ch/kaputt']);
    const errors = vi.spyOn(console, 'error').mockImplementation(() => {});
    mountFigures(document.body, m.loaders);
    expect(unknown!.querySelector('.demo-error')?.textContent).toBe('Unbekannte Demo „ch/gibt-es-nicht“.');
    browser.within([[failing!, true], [fine!, true]]);
    await shown();
    await settle();
    await settle();
    expect(failing!.querySelector('.demo-error')?.textContent).toBe('Die Demo „ch/kaputt“ konnte nicht geladen werden: kein Netz für ch/kaputt');
    expect(failing!.dataset.error).toContain('konnte nicht geladen werden');
    expect(m.mounts).toEqual(['ch/gut']);
    expect(errors).toHaveBeenCalled();
  });

  test('printing mounts every figure whose module has arrived, then asks the host to draw them', async () => {
    const { beforeSnapshotEvent } = await import('../../../src/gl/print');
    const figures = page('ch/a', 'ch/b', 'ch/c');
    const m = modules(['ch/a', 'ch/b', 'ch/c']);
    const drawForPrint = vi.spyOn(host, 'drawForPrint');
    mountFigures(document.body, m.loaders);
    browser.within(figures.map((f, i) => [f, i === 0]));
    await shown();
    await settle();
    runIdle();                 // ch/b's module arrives, ch/c's not yet
    await settle();
    expect(m.mounts).toEqual(['ch/a']);
    dispatchEvent(new Event(beforeSnapshotEvent));
    expect(m.mounts).toEqual(['ch/a', 'ch/b']);
    expect(drawForPrint).toHaveBeenCalled();
  });

  test('dispose removes every demo it mounted and mounts nothing after', async () => {
    const figures = page('ch/a', 'ch/b');
    const m = modules(['ch/a', 'ch/b']);
    const dispose = mountFigures(document.body, m.loaders);
    browser.within([[figures[0]!, true], [figures[1]!, false]]);
    await shown();
    await settle();
    expect(m.mounts).toEqual(['ch/a']);
    dispose();
    expect(m.disposed).toEqual(['ch/a']);
    browser.within([[figures[1]!, true]]);
    runIdle();
    await settle();
    expect(m.mounts).toEqual(['ch/a']);
  });
});

describe('in test mode', () => {
  test('every figure mounts, the far ones one per idle task; each holds the ready flag until it has', async () => {
    const { host, mountFigures } = await load('?test');
    const figures = page('ch/a', 'ch/b', 'ch/c');
    const m = modules(['ch/a', 'ch/b', 'ch/c']);
    mountFigures(document.body, m.loaders);
    expect(host.scheduled()).toContain('3 holds (figures to mount, images to load)');
    browser.within(figures.map((f, i) => [f, i === 1]));
    await shown();
    await settle();
    expect(m.mounts).toEqual(['ch/b']);
    expect(host.scheduled()).toContain('2 holds (figures to mount, images to load)');
    while (runIdle() > 0) await settle();
    expect(m.mounts).toEqual(['ch/b', 'ch/a', 'ch/c']);
    expect(host.scheduled().filter((s) => s.includes('holds'))).toEqual([]);
  });
});
