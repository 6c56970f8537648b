// The test hook `window.__gl`, installed in test mode only (`?test`). See README.md.
import { host } from './host';
import { testMode } from './testmode';

export interface GlDebug {
  /** Draw calls (drawArrays, drawElements, ...) since the page loaded. */
  readonly drawCalls: number;
  /** Programs linked since the page loaded (demos share one per shader pair; again after a context loss). */
  readonly links: number;
  /** Shader pairs named by the page's demo modules not linked ahead yet; programs linked ahead no demo drew with; programs demos drew with no module named. */
  linkAhead(): { pending: number; unused: number; unnamed: number };
  /** Demo frames handed to canvases since the page loaded. */
  readonly frames: number;
  /** WebGL contexts this page created (1 when any demo drew). */
  readonly contexts: number;
  /** How frames reach the figures (host/presenter.ts GlPath); null before the first demo starts. */
  readonly path: string | null;
  /** True while the shared context is lost. */
  readonly lost: boolean;
  /** How often the context was lost, and how often it came back, since the page loaded. */
  readonly losses: number;
  readonly restores: number;
  /** gl.getError() of the shared context: 0 (NO_ERROR) unless a GL call since the last look failed. */
  glError(): number;
  /** Live GL objects by kind. */
  resources(): Record<string, number>;
  /**
   * Draw playing and dragged demos as outside test mode: in motion, without multisampling, and
   * multisampled again once at rest (host/slot.ts). Off by default, so test pictures are still ones.
   */
  motion(on: boolean): void;
  /** Advance every playing animation by n frames of 1/60 s; resolves after they drew. */
  step(n: number): Promise<void>;
  /** Resolves after the next render pass. */
  nextPass(): Promise<void>;
  /**
   * Resolves once nothing is scheduled for two animation frames in a row: no render pass, no idle
   * task, no figure to mount or image to load, no page phase waited for. Rejects after `timeoutMs`
   * (default 10 s), naming what still was. (Time is frozen in test mode: an animation set playing
   * draws only when stepped, so it does not keep the page from settling.)
   */
  settled(timeoutMs?: number): Promise<void>;
  /** What is scheduled right now (empty when nothing). */
  scheduled(): string[];
  /** Loses the shared context (WEBGL_lose_context); resolves once the host saw the loss. */
  loseContext(): Promise<void>;
  /** Restores it; resolves after the first pass that redrew the demos. */
  restoreContext(): Promise<void>;
  /** Timing: first frame after becoming visible, per demo, and CPU ms per frame. */
  stats(): { demos: { demo: string; frames: number; firstFrameMs: number | null; moving: boolean }[]; frameMs: { total: number; init: number; display: number }[] };
}

declare global {
  interface Window {
    __gl?: GlDebug;
  }
}

function until(condition: () => boolean, what: string): Promise<void> {
  return new Promise((resolve, reject) => {
    const t0 = performance.now();
    const poll = () => {
      if (condition()) resolve();
      else if (performance.now() - t0 > 5000) reject(new Error(`timeout waiting for ${what}`));
      else setTimeout(poll, 5);
    };
    poll();
  });
}

/** See GlDebug.settled. Polls once per animation frame, which schedules nothing of the host's. */
function settled(timeoutMs: number): Promise<void> {
  return new Promise((resolve, reject) => {
    const t0 = performance.now();
    let quietFrames = 0;
    const look = (): void => {
      const pending = host.scheduled();
      quietFrames = pending.length === 0 ? quietFrames + 1 : 0;
      if (quietFrames >= 2) resolve();
      else if (performance.now() - t0 > timeoutMs) reject(new Error(`not settled after ${timeoutMs} ms: ${pending.join(', ')}`));
      else requestAnimationFrame(look);
    };
    requestAnimationFrame(look);
  });
}

export function installDebugHook(): void {
  if (!testMode || window.__gl) return;
  let loseExt: WEBGL_lose_context | null = null;
  const ext = () => (loseExt ??= host.context()?.getExtension('WEBGL_lose_context') ?? null);
  window.__gl = {
    get drawCalls() { return host.drawCalls; },
    get links() { return host.links; },
    linkAhead: () => host.linkAheadState(),
    get frames() { return host.framesDrawn; },
    get contexts() { return host.contextsCreated; },
    get path() { return host.path; },
    get lost() { return host.lost; },
    get losses() { return host.losses; },
    get restores() { return host.restores; },
    glError: () => host.context()?.getError() ?? 0,
    resources: () => ({ ...host.counts }),
    motion(on) {
      host.motion = on;
      host.request();
    },
    step: (n) => host.step(n),
    nextPass: () => host.nextPass(),
    settled: (timeoutMs = 10_000) => settled(timeoutMs),
    scheduled: () => host.scheduled(),
    async loseContext() {
      const e = ext();
      if (!e) throw new Error('WEBGL_lose_context not available');
      e.loseContext();
      await until(() => host.lost, 'webglcontextlost');
    },
    async restoreContext() {
      const e = ext();
      if (!e) throw new Error('WEBGL_lose_context not available');
      e.restoreContext();
      await until(() => !host.lost, 'webglcontextrestored');
      await host.nextPass();
    },
    stats: () => ({
      demos: host.stats().map((s) => ({
        demo: s.canvas.closest<HTMLElement>('figure')?.dataset.demo ?? '',
        frames: s.frames,
        firstFrameMs: s.firstFrameMs,
        moving: s.moving,
      })),
      frameMs: [...host.frameMs],
    }),
  };
}
