// The Cheops exercise (2.2.2): the reader types the apex angle phi of a side face; once it is
// right, the figure shows the construction: A, B, S, the vectors SA and SB and phi by (2.9).
import { Vec3 } from '../../math';
import { Demo, type Dispose, formatNumber } from '../../gl';
import { apexAngle, CHEOPS, checkAnswer, pyramid } from './cheops';
import { COLORS, formatVec, Scene } from './scene';

const SCALE = 0.01;   // metres -> drawing units

export function mount(figure: HTMLElement): Dispose {
  const demo = new Demo(figure, { aspect: 4 / 3 });
  const scene = new Scene(demo, { mode: '3d', extent: 2, center: new Vec3(0, 0.6, 0), azimuth: 30, elevation: 15 });
  const { S, A, B } = pyramid(CHEOPS.h, CHEOPS.a);
  const SA = A.subtract(S), SB = B.subtract(S);
  let solved = false;

  // The answer form, below the picture.
  const form = document.createElement('form');
  form.className = 'ch2-answer';
  form.noValidate = true;
  const label = document.createElement('label');
  label.textContent = 'Ihr Winkel φ in Grad: ';
  const input = document.createElement('input');
  Object.assign(input, { type: 'text', inputMode: 'decimal', autocomplete: 'off', size: 8 });
  input.className = 'demo-number';
  label.append(input);
  const check = document.createElement('button');
  check.type = 'submit';
  check.className = 'demo-button';
  check.textContent = 'Prüfen';
  const feedback = document.createElement('p');
  feedback.className = 'ch2-feedback';
  feedback.setAttribute('aria-live', 'polite');
  form.append(label, ' ', check, feedback);
  figure.insertBefore(form, figure.querySelector('figcaption'));
  form.addEventListener('submit', (e) => {
    e.preventDefault();
    const verdict = checkAnswer(input.value);
    input.removeAttribute('aria-invalid');
    switch (verdict.status) {
      case 'empty':
        feedback.textContent = 'Bitte geben Sie zuerst einen Winkel ein.';
        break;
      case 'invalid':
        input.setAttribute('aria-invalid', 'true');
        feedback.textContent = `«${verdict.text}» ist keine Zahl. Schreiben Sie den Winkel in Grad, zum Beispiel 45,2.`;
        break;
      case 'wrong':
        input.setAttribute('aria-invalid', 'true');
        feedback.textContent = `${formatNumber(verdict.value, 2)}° stimmt noch nicht. Tipp: Legen Sie den Nullpunkt in die Mitte der Grundfläche; dann ist S = (0, h, 0), und A, B liegen bei (±a/2, 0, ±a/2).`;
        break;
      case 'right':
        solved = true;
        feedback.textContent = `Richtig: φ = ${formatNumber(apexAngle(CHEOPS.h, CHEOPS.a), 2)}°. Die Abbildung zeigt jetzt die Rechnung.`;
        break;
    }
    feedback.dataset.status = verdict.status;
    demo.redraw();
  });
  demo.onReset(() => {
    solved = false;
    input.value = '';
    input.removeAttribute('aria-invalid');
    feedback.textContent = '';
    delete feedback.dataset.status;
  });

  const hidden = 'erscheint nach der richtigen Antwort';
  demo.readout({ label: 'S, A, B (m)', value: () => (solved ? `${formatVec(S, 0)}, ${formatVec(A, 0)}, ${formatVec(B, 0)}` : hidden) });
  demo.readout({ label: 'SA, SB', value: () => (solved ? `${formatVec(SA, 0)}, ${formatVec(SB, 0)}` : hidden) });
  demo.readout({
    label: 'φ = arccos(SA·SB / (|SA| |SB|))',
    value: () => (solved ? `arccos(${formatNumber(SA.dot(SB), 0)} / ${formatNumber(SA.length() * SB.length(), 0)}) = ${formatNumber(SA.angle(SB), 2)}°` : hidden),
  });
  demo.describe(() => (solved
    ? `Cheops-Pyramide mit Spitze S, Ecken A und B, Vektoren SA und SB und dem Winkel φ = ${formatNumber(SA.angle(SB), 1)}°`
    : `Cheops-Pyramide, Höhe ${CHEOPS.h} m, Kantenlänge ${CHEOPS.a} m; der Winkel an der Spitze ist gesucht`));

  return demo.start({
    init(gl) {
      scene.init(gl);
    },
    display(gl, frame) {
      scene.begin(gl, frame.width, frame.height);
      const s = (v: Vec3) => v.scale(SCALE);
      const half = (CHEOPS.a / 2) * SCALE, top = s(S);
      const base = [new Vec3(half, 0, half), new Vec3(half, 0, -half), new Vec3(-half, 0, -half), new Vec3(-half, 0, half)];
      // The four side faces, lit (normals outwards by the order of the corners).
      const { vArray, transform } = scene;
      transform.setLightPosition(gl, 3, 4, 5);
      transform.setShadingLevel(gl, 1);
      for (let i = 0; i < 4; i++) {
        const p = base[i]!, q = base[(i + 1) % 4]!;
        const n = q.subtract(p).cross(top.subtract(p));
        vArray.rewindBuffer(gl);
        vArray.setColor(0.85, 0.72, 0.45, solved ? 0.55 : 1);
        vArray.setNormal(n.x, n.y, n.z);
        for (const v of [p, q, top]) vArray.putVertex(v.x, v.y, v.z);
        vArray.copyBuffer(gl);
        if (solved) gl.depthMask(false);
        vArray.drawArrays(gl, gl.TRIANGLES);
        gl.depthMask(true);
      }
      transform.setShadingLevel(gl, 0);
      scene.polyBand(gl, [...base, base[0]!], [0.6, 0.5, 0.3], 1.5);
      if (!solved) {
        scene.dashed(gl, Vec3.ZERO, top, COLORS.white);
        scene.label(gl, top.scale(0.5), 'h = 146 m');
        scene.label(gl, base[3]!.add(base[0]!).scale(0.5), 'a = 230 m');
        return;
      }
      scene.arrow(gl, top, s(A), COLORS.a, 4);
      scene.arrow(gl, top, s(B), COLORS.b, 4);
      scene.arc(gl, top, SA, SB, 0.45, COLORS.c, { fill: [...COLORS.c, 0.35] });
      scene.dashed(gl, Vec3.ZERO, top, COLORS.grey);
      scene.label(gl, top, 'S');
      scene.label(gl, s(A), 'A', COLORS.a);
      scene.label(gl, s(B), 'B', COLORS.b);
      scene.label(gl, top.add(SA.normalize().add(SB.normalize()).normalize().scale(0.6)), `φ = ${formatNumber(SA.angle(SB), 1)}°`, COLORS.c);
    },
  });
}
