// The host's bookkeeping of one demo: its size, whether it is seen, what it needs next, its clock.
import { testMode } from '../testmode';
import type { Client } from './contract';
import { heightFor } from './layout';

/**
 * A demo drawn again within this many ms is in motion (dragged, a slider pulled); its still frame
 * follows after as long a rest. A software renderer takes several frames' time for a frame.
 */
export const REST_MS = 150;

export class Slot {
  /** Drawing buffer size in device pixels (0 until laid out). */
  width = 0;
  height = 0;
  visible = false;
  /** Within a screen height of the viewport: it may set up ahead of time. */
  near = false;
  /** Its visibility has been reported at least once. */
  seen = false;
  dirty = true;
  failed = false;
  initialized = false;
  needsReshape = true;
  /** The animation clock in seconds. */
  time = 0;
  /** performance.now() of the previous animation frame; null after a pause or a jump. */
  lastTick: number | null = null;
  /** Test mode: frames to advance on the next pass. */
  pendingSteps = 0;
  frames = 0;
  visibleSince: number | null = null;
  firstFrameMs: number | null = null;
  /** The last frame was drawn in motion, without multisampling: a still one follows at rest. */
  rough = false;
  /** Pass time of the last frame. */
  lastDrawn = -Infinity;

  constructor(readonly client: Client) {}

  /** Playing by itself: outside test mode, where time is frozen. */
  get running(): boolean {
    return this.client.playing && !testMode;
  }

  /** Something changed, or the animation goes on. */
  get wanted(): boolean {
    return this.dirty || this.pendingSteps > 0 || this.running;
  }

  /** Drawn in motion and resting since: its still frame is due. */
  atRest(now: number): boolean {
    return this.rough && !this.wanted && now - this.lastDrawn >= REST_MS;
  }

  /** Playing, or drawn a moment ago (dragged): its frames may be drawn without multisampling. */
  inMotion(now: number): boolean {
    return this.client.playing || now - this.lastDrawn < REST_MS;
  }

  /** Its seconds since the last frame (0 when paused, after a jump, or in test mode, where steps count). */
  tick(now: number): number {
    let dt = 0;
    if (testMode) {
      dt = this.pendingSteps / 60;
    } else if (this.client.playing) {
      dt = this.lastTick === null ? 0 : Math.min((now - this.lastTick) / 1000, 0.1);
      this.lastTick = now;
    }
    this.pendingSteps = 0;
    return dt;
  }

  /** It came onto the screen or left it. */
  onScreen(inside: boolean): void {
    this.seen = true;
    this.visible = inside;
    if (inside) {
      this.visibleSince ??= performance.now();
      if (this.frames === 0 || this.client.playing) this.dirty = true;
    } else {
      this.lastTick = null;   // an animation off-screen stands still, without a jump on return
    }
  }

  /** Its canvas is `width` device pixels wide now. */
  resized(width: number): void {
    const height = heightFor(width, this.client.aspect);
    if (width === this.width && height === this.height) return;
    // The canvas keeps its picture (stretched) until the frame at the new size replaces it:
    // setting its size now would blank it until then (fitCanvas).
    this.width = width;
    this.height = height;
    this.needsReshape = true;
    this.dirty = true;
  }

  /** A frame is on its canvas. */
  frameShown(): void {
    this.frames++;
    if (this.firstFrameMs === null && this.visibleSince !== null) this.firstFrameMs = performance.now() - this.visibleSince;
    this.client.afterFrame(this.frames);
  }
}
