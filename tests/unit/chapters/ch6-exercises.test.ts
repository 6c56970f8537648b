// @vitest-environment happy-dom
// Chapter 6's exercises against the text and the figures they use: every exercise has its aside in
// text.html, the asides print the numbers the exercises compute with (exercises.ts `given`), and
// the clipping figure starts where the answers file says, with the keys the figure exercise reads.
import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { describe, expect, it } from 'vitest';
import { exercises, given } from '../../../src/chapters/ch6/exercises';
import { initialState } from './demo-controls';
import { answers } from '../../exercises/ch6.answers';

const ROOT = resolve(__dirname, '../../..');
const text = readFileSync(resolve(ROOT, 'src/chapters/ch6/text.html'), 'utf8');
const source = (demo: string) => readFileSync(resolve(ROOT, `src/chapters/ch6/${demo}.demo.ts`), 'utf8');
/** A number as the text writes it: with the decimal comma (the book's notation, its foreword). */
const de = (x: number | undefined) => String(x).replace('.', ',');

describe('chapter 6 exercises in the text', () => {
  it('the asides print the numbers the exercises compute with', () => {
    const { pm, frustum: fr, ndcX, plate, tiefe, viewport: vp, corner, stereo: st } = given;
    expect(text).toContain(`$\\ell = ${de(pm.l)}$, $r = ${de(pm.r)}$, $b = ${de(pm.b)}$, $t = ${de(pm.t)}$, $n = ${de(pm.n)}$ und $f = ${de(pm.f)}$`);
    expect(text).toContain(`$\\ell = ${de(fr.l)}$, $r = ${de(fr.r)}$, $b = ${de(fr.b)}$, $t = ${de(fr.t)}$, $n = ${de(fr.n)}$ und $f = ${de(fr.f)}$`);
    expect(text).toContain(`$\\mathbf x = (${de(ndcX.x)}; ${de(ndcX.y)}; ${de(ndcX.z)})$`);
    expect(text).toContain(`($\\ell = ${de(fr.l)}$, $r = ${de(fr.r)}$, $b = ${de(fr.b)}$, $t = ${de(fr.t)}$, near $= ${de(fr.n)}$, far $= ${de(fr.f)}$)`);
    const [x0, x1, y0, y1, z0, z1] = [plate.min.x, plate.max.x, plate.min.y, plate.max.y, plate.min.z, plate.max.z].map((c) => +c.toFixed(6));   // as the text writes them
    expect(text).toContain(`$${de(x0)} \\le x \\le ${de(x1)}$, $${de(y0)} \\le y \\le ${de(y1)}$ und $${de(z0)} \\le z \\le ${de(z1)}$`);
    expect(text).toContain(`near $n = ${de(tiefe.n)}$ und far $f = ${de(tiefe.f)}$`);
    expect(text).toContain(`<code>gl.viewport(${vp.x0}, ${vp.y0}, ${vp.width}, ${vp.height})</code>`);
    expect(text).toContain(`$(x_n, y_n) = (${de(corner.x)}; ${de(corner.y)})$`);
    expect(text).toContain(`$e = ${de(st.e)}$ nebeneinander, die Leinwand ist $w = ${de(st.w)}$ breit und $d = ${de(st.d)}$ entfernt, die near-Ebene liegt bei $n = ${de(st.n)}$`);
  });
});

describe('chapter 6 exercises and their figures', () => {
  it('the clipping figure starts where the answers file says, with the frustum of the aside', async () => {
    const initial = answers['platte-far']!.initial!;
    expect(await initialState('ch6/frustum-clipping')).toEqual(initial);
    const { frustum: fr } = given;
    expect([initial.left, initial.right, initial.bottom, initial.top, initial.near, initial.far].map(Number)).toEqual([fr.l, fr.r, fr.b, fr.t, fr.n, fr.f]);
  });

  it('the division figure has the frustum of the NDC exercise, the viewport figure its corner C', () => {
    const { frustum: fr, corner } = given;
    expect(source('perspektive-division')).toContain(`const [L, R, B, T, N, F] = [${fr.l}, ${fr.r}, ${fr.b}, ${fr.t}, ${fr.n}, ${fr.f}];`);
    expect(source('viewport')).toContain(`C: new Vec3(${corner.x}, ${corner.y}, 0)`);
  });
});
