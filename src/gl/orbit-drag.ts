// Dragging on a figure's canvas orbits the camera around the scene, by moving the figure's
// azimuth and elevation sliders (the notes' programs did it with the arrow keys, 5.4.1).
import type { Slider } from './controls';

export interface DragOrbitOptions {
  /** Slider whose value the horizontal drag changes (degrees). */
  azimuth: Slider;
  /** Slider whose value the vertical drag changes (degrees). */
  elevation: Slider;
  /** Degrees per CSS pixel dragged; default 0.5. */
  degreesPerPixel?: number;
}

/**
 * An orbit drag past the end of a full-circle range comes back in at the other end (181° is
 * −179° on a −180..180 slider); any other range keeps the value as it is (the slider clamps).
 */
export function wrapDegrees(value: number, min: number, max: number): number {
  const span = max - min;
  if (Math.abs(span - 360) > 1e-9) return value;
  let v = value;
  while (v > max) v -= span;
  while (v < min) v += span;
  return v;
}

/**
 * Mouse and pen: horizontal -> azimuth, vertical -> elevation. Touch: one finger sideways ->
 * azimuth (a vertical swipe scrolls the page, the canvas has touch-action: pan-y), two fingers up
 * or down -> elevation. Past the end of a full-circle azimuth range (-180..180) the drag wraps
 * around. A press whose default an earlier listener prevented (a PointerHandles handle grabbed
 * it) does not orbit.
 */
export function dragOrbit(canvas: HTMLCanvasElement, options: DragOrbitOptions): void {
    const k = options.degreesPerPixel ?? 0.5;
    const { azimuth, elevation } = options;
    const turn = (dx: number) => (azimuth.value = wrapDegrees(azimuth.value - dx * k, azimuth.min, azimuth.max));
    let last: { x: number; y: number; id: number; touch: boolean } | null = null;
    const fingers = new Set<number>();   // touch pointers down on the canvas
    canvas.classList.add('demo-draggable');
    canvas.addEventListener('pointerdown', (e) => {
      if (e.pointerType === 'touch') fingers.add(e.pointerId);
      if (e.defaultPrevented) return;
      if (fingers.size > 1) {            // a second finger: the pinch below takes over
        last = null;
        return;
      }
      last = { x: e.clientX, y: e.clientY, id: e.pointerId, touch: e.pointerType === 'touch' };
      canvas.setPointerCapture(e.pointerId);
      canvas.focus({ preventScroll: true });
      e.preventDefault();                // no text selection while dragging
    });
    canvas.addEventListener('pointermove', (e) => {
      if (!last || e.pointerId !== last.id) return;
      // Grab the scene: dragging right turns it to the right, dragging down shows it from higher up.
      turn(e.clientX - last.x);
      if (!last.touch) elevation.value += (e.clientY - last.y) * k;
      last = { ...last, x: e.clientX, y: e.clientY };
    });
    const end = (e: PointerEvent) => {
      fingers.delete(e.pointerId);
      if (last?.id === e.pointerId) last = null;
    };
    canvas.addEventListener('pointerup', end);
    canvas.addEventListener('pointercancel', end);
    // Two fingers: the mean height of the touches drives the elevation. Touch events, not pointer
    // events, because only a cancelable touchmove keeps the page from scrolling under them.
    let pinchY: number | null = null;
    const meanY = (t: TouchList) => (t[0]!.clientY + t[1]!.clientY) / 2;
    const pinch = (e: TouchEvent) => {
      if (e.touches.length < 2) {
        pinchY = null;
        return;
      }
      e.preventDefault();
      const y = meanY(e.touches);
      if (pinchY !== null) elevation.value += (y - pinchY) * k;
      pinchY = y;
    };
    canvas.addEventListener('touchstart', pinch, { passive: false });
    canvas.addEventListener('touchmove', pinch, { passive: false });
    canvas.addEventListener('touchend', pinch);
    canvas.addEventListener('touchcancel', () => (pinchY = null));
}
