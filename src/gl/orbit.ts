// The azimuth and elevation sliders of a camera (or a light) on a sphere about the origin, the two
// angles of lookAt2 (the Azimut-Elevation-Prinzip, 1.4): keys, and a drag on the canvas that turns them (demo.dragOrbit).
import type { Demo } from './demo';
import type { Slider } from './controls';

export interface OrbitOptions {
  /** Initial azimuth and elevation in degrees. */
  readonly azimuth: number;
  readonly elevation: number;
  /** The elevation slider's range; default [-90, 90] (the azimuth's is always -180..180, wrapping round when dragged). */
  readonly elevationRange?: readonly [min: number, max: number];
  /** The sliders' labels (also their link keys); default 'Azimut' and 'Elevation'. */
  readonly labels?: readonly [azimuth: string, elevation: string];
  /**
   * Dragging on the canvas turns them (default true). False: no drag, or one added later with
   * `demo.dragOrbit(sliders)`, after the PointerHandles that should take a press first.
   */
  readonly drag?: boolean;
}

/** Two sliders, made in this order. */
export interface OrbitSliders {
  readonly azimuth: Slider;
  readonly elevation: Slider;
}

/**
 * The sliders for `transform.lookAt2(gl, r, azimuth.value, elevation.value)`: ←/→ step the
 * azimuth, ↓/↑ the elevation, and a drag on the canvas turns both.
 */
export function orbitSliders(demo: Demo, options: OrbitOptions): OrbitSliders {
  const [azimuthLabel, elevationLabel] = options.labels ?? ['Azimut', 'Elevation'];
  const [min, max] = options.elevationRange ?? [-90, 90];
  const azimuth = demo.slider({ label: azimuthLabel, min: -180, max: 180, value: options.azimuth, unit: '°', keys: ['ArrowLeft', 'ArrowRight'] });
  const elevation = demo.slider({ label: elevationLabel, min, max, value: options.elevation, unit: '°', keys: ['ArrowDown', 'ArrowUp'] });
  if (options.drag ?? true) demo.dragOrbit({ azimuth, elevation });
  return { azimuth, elevation };
}
