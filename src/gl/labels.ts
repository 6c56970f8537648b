// Text labels at 3D points: small HTML elements over the canvas, placed where the point's image
// lies. The point is projected exactly as the shaders do it, x_clip = P · V · M · (x, 1), then
// divided by w (NDC) and mapped into the current viewport (1.7, viewport transformation). The
// labels are plain text, so they stay sharp and readable at any zoom; screen readers skip them
// (aria-hidden) and get the demo's live description instead.
//
//   const labels = new Labels(demo.overlay);             // in mount
//   labels.clear();                                      // at the start of display
//   labels.put(gl, transform, 'P', new Vec3(1, 0, 0));   // after setting M, V, P and the viewport
//
// A label whose point is behind the camera or outside the viewing volume is hidden.
import './labels.css';
import { Vec3, Vec4 } from '../math';
import { host } from './host';
import type { Transform } from './transform';

export interface LabelOptions {
  /** Text colour (r, g, b in 0..1); default light grey. */
  color?: Vec3;
  /** 'corner' (default): text above right of the point; 'center': centred on it. */
  align?: 'corner' | 'center';
}

export class Labels {
  private readonly layer: HTMLElement;
  private readonly pool: HTMLElement[] = [];
  private used = 0;

  /** @param overlay - the positioned box around the canvas (`demo.overlay`) */
  constructor(overlay: HTMLElement) {
    this.layer = document.createElement('div');
    this.layer.className = 'gl-labels';
    this.layer.setAttribute('aria-hidden', 'true');
    overlay.append(this.layer);
  }

  /** Hides every label; call at the start of each frame, then put the labels of this frame. */
  clear(): void {
    for (const e of this.pool) e.hidden = true;
    this.used = 0;
  }

  /**
   * Shows `text` at the point p of the current Objekt-System of `transform` (its M, V, P), in
   * the current viewport of gl.
   * @returns false when the point is not visible (behind the camera or clipped) and the label stays hidden
   */
  put(gl: WebGL2RenderingContext, transform: Transform, text: string, p: Vec3, options: LabelOptions = {}): boolean {
    const clip = transform.getP().postMultiply(transform.getV()).postMultiply(transform.getM()).transform(Vec4.point(p));
    if (!(clip.w > 0)) return false;
    const x = clip.x / clip.w, y = clip.y / clip.w, z = clip.z / clip.w;   // NDC
    if (Math.abs(x) > 1 || Math.abs(y) > 1 || Math.abs(z) > 1) return false;
    const [vx, vy, vw, vh] = gl.getParameter(gl.VIEWPORT) as Int32Array;
    // The demo's canvas size: the shared drawing buffer is larger than one demo.
    const size = host.currentSize();
    const W = size?.width ?? gl.drawingBufferWidth, H = size?.height ?? gl.drawingBufferHeight;
    // Viewport transformation in device pixels, then as a fraction of the canvas (y downwards in CSS).
    const px = vx! + ((x + 1) / 2) * vw!;
    const py = vy! + ((y + 1) / 2) * vh!;
    const e = this.pool[this.used] ?? this.create();
    this.used++;
    if (e.textContent !== text) e.textContent = text;
    e.style.left = `${(100 * px) / W}%`;
    e.style.top = `${100 - (100 * py) / H}%`;
    const c = options.color ?? new Vec3(0.85, 0.85, 0.85);
    e.style.color = `rgb(${Math.round(255 * c.x)} ${Math.round(255 * c.y)} ${Math.round(255 * c.z)})`;
    e.dataset.align = options.align ?? 'corner';
    e.hidden = false;
    return true;
  }

  /** The visible labels' texts (for tests and debugging). */
  texts(): string[] {
    return this.pool.filter((e) => !e.hidden).map((e) => e.textContent ?? '');
  }

  private create(): HTMLElement {
    const e = document.createElement('span');
    e.className = 'gl-label';
    this.layer.append(e);
    this.pool.push(e);
    return e;
  }
}
