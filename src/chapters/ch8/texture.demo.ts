// Textures (8.2): a generated checkerboard or a bundled picture on a square or a cube. Every
// corner has texture coordinates (s, t); outside [0, 1] the wrap mode decides: REPEAT drops
// the integer part (periodic), MIRRORED_REPEAT mirrors every other copy, CLAMP_TO_EDGE repeats
// the edge texels. The filters decide what a pixel between texels gets: NEAREST the closest
// texel, LINEAR a blend of the four nearest; mipmaps are smaller copies for distant surfaces.
import {
  checkerboard, Demo, type Dispose, figureHeader, fitPerspective, formatShort, initShaders, loadTextureImage, type MagFilter, type MinFilter, Texture, Transform, VertexArray, type Wrap,
} from '../../gl';
import vShaderTex from './vShaderTex.vert?raw';
import fShaderTex from './fShaderTex.frag?raw';
import { type Corners, putCube, putSquare } from './geometry';

const WRAPS: Record<Wrap, string> = { REPEAT: 'REPEAT', MIRRORED_REPEAT: 'MIRRORED_REPEAT', CLAMP_TO_EDGE: 'CLAMP_TO_EDGE' };
const MAGS: Record<MagFilter, string> = { NEAREST: 'NEAREST', LINEAR: 'LINEAR' };
const MINS = { NEAREST: 'NEAREST', LINEAR: 'LINEAR', LINEAR_MIPMAP_LINEAR: 'LINEAR_MIPMAP_LINEAR (Mipmaps)' } satisfies Partial<Record<MinFilter, string>>;
const PRESETS: { label: string; corners: Corners }[] = [
  { label: '[0, 1]²', corners: [[0, 0], [1, 0], [1, 1], [0, 1]] },
  { label: '[0, 3]²', corners: [[0, 0], [3, 0], [3, 3], [0, 3]] },
  { label: '[−1, 2]²', corners: [[-1, -1], [2, -1], [2, 2], [-1, 2]] },
];

export const header = figureHeader({ aspect: 4 / 3, shaders: { texture: [vShaderTex, fShaderTex] } });

export function mount(figure: HTMLElement): Dispose {
  const demo = new Demo(figure, header);
  const picture = demo.radio({ label: 'Textur', options: { checker: 'Schachbrett (erzeugt)', photo: 'Bild haus.png' }, value: 'checker' });
  const body = demo.radio({ label: 'Körper', options: { square: 'Quadrat', cube: 'Würfel' }, value: 'square' });
  const wrap = demo.radio({ label: 'Wrap-Modus', options: WRAPS, value: 'REPEAT' });
  const mag = demo.radio({ label: 'Vergrösserung (MAG_FILTER)', options: MAGS, value: 'NEAREST' });
  const min = demo.radio({ label: 'Verkleinerung (MIN_FILTER)', options: MINS, value: 'LINEAR_MIPMAP_LINEAR' });
  const zoom = demo.slider({ label: 'Zoom', min: 0.1, max: 12, step: 0.1, value: 1 });
  const tilt = demo.slider({ label: 'Neigung', min: -85, max: 85, value: 0, unit: '°', keys: ['ArrowDown', 'ArrowUp'] });
  const turn = demo.slider({ label: 'Drehung', min: -180, max: 180, value: 0, unit: '°', keys: ['ArrowLeft', 'ArrowRight'] });
  // Corners A (bottom left), B (bottom right), C (top right), D (top left).
  const st = PRESETS[1]!.corners.map((c, i) => [
    demo.slider({ label: `${'ABCD'[i]}: s`, min: -2, max: 4, step: 0.25, value: c[0] }),
    demo.slider({ label: `${'ABCD'[i]}: t`, min: -2, max: 4, step: 0.25, value: c[1] }),
  ] as const);
  for (const p of PRESETS) {
    demo.button({ label: `Koordinaten ${p.label}`, onClick: () => p.corners.forEach((c, i) => { st[i]![0].value = c[0]; st[i]![1].value = c[1]; }) });
  }
  const corners = (): Corners => st.map(([s, t]) => [s.value, t.value] as const) as unknown as Corners;

  const board = checkerboard(8, 2, [230, 230, 230], [200, 40, 40]);   // 16 x 16 texels
  let photo: ImageBitmap | null = null;
  const size = () => (picture.value === 'checker' ? board : photo!);
  demo.readout({ label: 'Textur', value: () => `${size().width} × ${size().height} Texel` });
  demo.readout({ label: '(s, t) der Ecken A, B, C, D', value: () => corners().map(([s, t]) => `(${formatShort(s, 2)}; ${formatShort(t, 2)})`).join('  ') });
  demo.readout({ label: 'Texel pro Kante', value: () => `${formatShort(size().width * Math.abs(corners()[1][0] - corners()[0][0]), 1)} (von A nach B)` });
  demo.matrix({ label: 'M', value: () => transform.getM() });
  demo.describe(() => `${picture.value === 'checker' ? 'Schachbrett' : 'Bild eines Hauses'} auf ${body.value === 'square' ? 'einem Quadrat' : 'einem Würfel'}, Wrap-Modus ${wrap.value}, Filter ${mag.value} / ${min.value}, Zoom ${formatShort(zoom.value, 1)}`);

  let vArray: VertexArray;
  let transform: Transform;
  let program: WebGLProgram;
  let textures: Record<'checker' | 'photo', Texture>;
  let canvas = { width: 4, height: 3 };            // the canvas size, set by reshape

  const listener = {
    init(gl: WebGL2RenderingContext) {
      program = initShaders(gl, ...header.shaders.texture);
      vArray = new VertexArray(gl, program, 64);
      transform = new Transform(gl, program);
      textures = { checker: new Texture(gl, board), photo: new Texture(gl, photo!) };
    },
    reshape(_gl: WebGL2RenderingContext, width: number, height: number) {
      canvas = { width, height };
    },
    display(gl: WebGL2RenderingContext) {
      gl.clearColor(0.1, 0.1, 0.12, 1);
      gl.enable(gl.DEPTH_TEST);
      gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
      const w = 0.35 / zoom.value;                          // zoom: a narrower frustum
      transform.setP(gl, fitPerspective(canvas, w, 1, 50));
      transform.resetV(gl);
      transform.resetM(gl);
      transform.setLightPosition(gl, 3, 4, 6);
      transform.translateM(gl, 0, 0, -6);
      transform.rotateM(gl, tilt.value, 1, 0, 0);
      transform.rotateM(gl, turn.value, 0, 1, 0);
      const texture = textures[picture.value];
      texture.setWrap(gl, wrap.value);
      texture.setFilter(gl, min.value, mag.value);
      texture.bind(gl, program, 'tex', 0);
      gl.uniform1i(gl.getUniformLocation(program, 'shadingLevel'), body.value === 'cube' ? 1 : 0);
      vArray.rewindBuffer(gl);
      vArray.setColor(1, 1, 1);
      if (body.value === 'square') putSquare(vArray, corners());
      else putCube(vArray, corners());
      vArray.copyBuffer(gl);
      vArray.drawArrays(gl, gl.TRIANGLES);
    },
  };

  // The picture is decoded before the demo starts, so init can make both textures at once
  // (also after a context loss).
  let stop: Dispose | null = null;
  let disposed = false;
  loadTextureImage(new URL('/textures/haus.png', import.meta.url)).then(
    (image) => {
      if (disposed) return;
      photo = image;
      stop = demo.start(listener);
    },
    (error: unknown) => {
      if (disposed) return;
      stop = demo.start({ init() { throw error; }, display() {} });
    },
  );
  return () => {
    disposed = true;
    stop?.();
  };
}
