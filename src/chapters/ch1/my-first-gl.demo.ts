// MyFirstGL (1.8): the smallest program, an empty window in its clear colour. Like the notes'
// program, init asks for the versions of OpenGL (here: WebGL) and of the shading language.
import { Demo, type Dispose, figureHeader, formatNumber } from '../../gl';

export const header = figureHeader({ aspect: 800 / 600, shaders: {} });

export function mount(figure: HTMLElement): Dispose {
  const demo = new Demo(figure, header);
  const red = demo.slider({ label: 'Rot', min: 0, max: 1, step: 0.05, value: 0 });
  const green = demo.slider({ label: 'Grün', min: 0, max: 1, step: 0.05, value: 0 });
  const blue = demo.slider({ label: 'Blau', min: 0, max: 1, step: 0.05, value: 1 });
  let version = '';
  let shadingLanguage = '';
  demo.readout({ label: 'OpenGL-Version', value: () => version });
  demo.readout({ label: 'Shading Language', value: () => shadingLanguage });
  const rgb = () => [red, green, blue].map((c) => formatNumber(c.value, 2)).join(' / ');
  demo.readout({ label: 'Hintergrundfarbe (R / G / B)', value: rgb });
  demo.describe(() => `Leeres Fenster in der Hintergrundfarbe Rot / Grün / Blau = ${rgb()}`);

  return demo.start({
    init(gl) {
      version = String(gl.getParameter(gl.VERSION));
      shadingLanguage = String(gl.getParameter(gl.SHADING_LANGUAGE_VERSION));
    },
    display(gl) {
      gl.clearColor(red.value, green.value, blue.value, 1);   // background colour (RGBA)
      gl.clear(gl.COLOR_BUFFER_BIT);
    },
  });
}
