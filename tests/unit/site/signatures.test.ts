// @vitest-environment happy-dom
// What the text says is what the code does: every signature a chapter text marks
// (`<code data-signature="Transform.rotateM">rotateM(gl, angleDeg, x, y, z)</code>`) has the
// parameters of the member's declaration, in their order, read with the TypeScript compiler API
// from the files of the Quelltext page; every marked call (`data-call`) passes as many arguments
// as the member takes, and `gl` where it takes the context. Sections 1.8.x write no signature of
// these classes without a mark. The build turns each mark into a link to the member's source.
import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import ts from 'typescript';
import { describe, expect, it } from 'vitest';
import { processChapter, type ChapterOptions, type SignatureMark } from '../../../src/site/build/chapter.ts';
import { readChapterText } from '../../../src/site/build/chapter-text.ts';
import { loadDemoAspects } from '../../../src/site/build/headers.ts';
import { membersOf, sourceFiles } from '../../../src/site/build/quelltext.ts';
import { loadSite } from '../../../src/site/build/site.ts';
import { type Declared, declarationsOf, showParameters } from './declarations.ts';

const root = resolve(__dirname, '../../..');
const read = (path: string): string => readFileSync(resolve(root, path), 'utf8');
const site = loadSite({ root, missingDemo: 'error', warn: () => {}, demoAspects: await loadDemoAspects(root) });
const declared = new Map<string, Declared>(sourceFiles.flatMap((f) => [...declarationsOf(f.file, read(f.file))]));

/** What a piece of code in the text writes: `new C(…)`, `recv.name(…)`, `name(…)`, `recv.field`, with its arguments. */
interface Written {
  readonly isNew: boolean;
  readonly receiver: string | undefined;
  readonly name: string;
  readonly args: readonly ts.Expression[] | undefined;
}

/** The code of a mark parsed as one TypeScript expression, or a message why it is none. */
function parseWritten(text: string): Written | string {
  const { diagnostics = [] } = ts.transpileModule(`(${text});`, { reportDiagnostics: true });
  if (diagnostics.length > 0) return `«${text}» is no TypeScript expression: ${ts.flattenDiagnosticMessageText(diagnostics[0]!.messageText, ' ')}`;
  const sf = ts.createSourceFile('text.ts', `(${text});`, ts.ScriptTarget.Latest, true);
  let e = (sf.statements[0] as ts.ExpressionStatement).expression;
  while (ts.isParenthesizedExpression(e)) e = e.expression;
  const callee = (c: ts.Expression): Omit<Written, 'isNew' | 'args'> | undefined => {
    if (ts.isIdentifier(c)) return { receiver: undefined, name: c.text };
    if (ts.isPropertyAccessExpression(c) && ts.isIdentifier(c.expression)) return { receiver: c.expression.text, name: c.name.text };
    return undefined;
  };
  if (ts.isNewExpression(e) || ts.isCallExpression(e)) {
    const c = callee(e.expression);
    if (c) return { ...c, isNew: ts.isNewExpression(e), args: e.arguments ?? [] };
  } else {
    const c = callee(e);
    if (c) return { ...c, isNew: false, args: undefined };
  }
  return `«${text}» is neither a call, a new nor a field`;
}

/** A parameter as a signature writes it: `x`, `a = 1`, `...entries`. */
function writtenParameter(arg: ts.Expression): { name: string; initializer?: string; rest: boolean } | undefined {
  if (ts.isIdentifier(arg)) return { name: arg.text, rest: false };
  if (ts.isSpreadElement(arg) && ts.isIdentifier(arg.expression)) return { name: arg.expression.text, rest: true };
  if (ts.isBinaryExpression(arg) && arg.operatorToken.kind === ts.SyntaxKind.EqualsToken && ts.isIdentifier(arg.left)) {
    return { name: arg.left.text, initializer: arg.right.getText(), rest: false };
  }
  return undefined;
}

/** Why a mark does not agree with the code, naming both; undefined when it does. */
export function disagreement(mark: SignatureMark, table: ReadonlyMap<string, Declared> = declared): string | undefined {
  const d = table.get(mark.name);
  const where = `${mark.written}: <code data-${mark.kind}="${mark.name}">${mark.text}</code>`;
  if (!d) return `${where}: no public ${mark.name} in ${sourceFiles.map((f) => f.file).join(', ')}`;
  const member = mark.name.split('.').pop()!;
  const cls = mark.name.includes('.') ? mark.name.split('.')[0]! : undefined;
  const code = d.kind === 'property' ? `${mark.name} (a field)` : d.signatures.map((s) => `${d.kind === 'constructor' ? `new ${cls}` : member}(${showParameters(s)})`).join(' | ');
  const differs = (why: string) => `${where} ${why}; ${d.at} declares ${code}`;
  const w = parseWritten(mark.text);
  if (typeof w === 'string') return `${where}: ${w}; ${d.at} declares ${code}`;
  if (d.kind === 'property') {
    if (w.args !== undefined || w.name !== member) return differs(`is not the field ${member}`);
    return w.receiver === cls && !d.isStatic ? differs(`reads an instance field from the class ${cls}`) : undefined;
  }
  if (w.args === undefined) return differs('writes no parameter list');
  if (d.kind === 'constructor' ? !(w.isNew && w.name === cls) : (w.isNew || w.name !== member)) return differs(`does not ${d.kind === 'constructor' ? `construct a ${cls}` : `name ${member}`}`);
  if (d.kind === 'method' && w.receiver !== undefined && (w.receiver === cls) !== d.isStatic) {
    return differs(d.isStatic ? `calls the static ${member} on an object, write ${cls}.${member}` : `calls ${member} on the class ${cls}; it is a method of its objects`);
  }
  if (mark.kind === 'call') {
    const fits = d.signatures.some((s) => {
      const required = s.filter((p) => !p.optional).length;
      const takes = s.some((p) => p.rest) ? Infinity : s.length;
      const glRight = s.every((p, i) => p.name !== 'gl' || (w.args![i] !== undefined && ts.isIdentifier(w.args![i]!) && w.args![i]!.getText() === 'gl'));
      return w.args!.length >= required && w.args!.length <= takes && glRight;
    });
    return fits ? undefined : differs(`passes ${w.args.length} argument${w.args.length === 1 ? '' : 's'}${d.signatures.some((s) => s[0]?.name === 'gl') ? ' (gl first)' : ''}`);
  }
  const params = w.args.map(writtenParameter);
  if (params.some((p) => p === undefined)) return differs('writes an expression where the signature names a parameter');
  const agrees = d.signatures.some((s) => s.length === params.length && s.every((p, i) => {
    const t = params[i]!;
    return t.name === p.name && t.rest === p.rest && (t.initializer === undefined || t.initializer === p.initializer);
  }));
  return agrees ? undefined : differs(`has the parameters (${w.args.map((a) => a.getText()).join(', ')})`);
}

const marks = site.chapters.flatMap((c) => c.result.signatures);

describe('the signatures in the text are those of the code', () => {
  it('chapter 1 marks the signatures of its helper classes: VertexArray, Transform, Vec3, Mat4 and initShaders, with their constructors and fields', () => {
    const names = new Set(marks.map((m) => m.name));
    for (const name of ['initShaders', 'VertexArray.constructor', 'VertexArray.rewindBuffer', 'VertexArray.drawArrays2', 'Transform.constructor', 'Transform.resetM',
      'Transform.rotateM', 'Transform.lookAt2', 'Vec3.constructor', 'Vec3.x', 'Vec3.cross', 'Mat4.rotate', 'Mat4.lookAt']) {
      expect(names, name).toContain(name);
    }
    expect(marks.filter((m) => m.kind === 'signature').length).toBeGreaterThan(40);
  });

  it.each(marks.map((m) => [`${m.name}: ${m.text}`, m] as const))('%s', (_, mark) => {
    expect(disagreement(mark) ?? 'agrees with the code').toBe('agrees with the code');   // else the message names both
  });

  it('a wrong signature fails, naming the text and the declaration', () => {
    const at = 'src/chapters/ch1/text/08-jogl-programme.html:1';
    const mark = (name: string, text: string, kind: 'signature' | 'call' = 'signature'): SignatureMark => ({ name, kind, text, written: at });
    expect(disagreement(mark('Transform.rotateM', 'rotateM(phi, x, y, z)'))).toMatch(
      /^src\/chapters\/ch1\/text\/08-jogl-programme\.html:1: <code data-signature="Transform\.rotateM">rotateM\(phi, x, y, z\)<\/code> has the parameters \(phi, x, y, z\); src\/gl\/transform\.ts:\d+ declares rotateM\(gl, angleDeg, x, y, z\)$/);
    expect(disagreement(mark('Transform.resetM', 'resetM()'))).toMatch(/declares resetM\(gl\)$/);
    expect(disagreement(mark('VertexArray.rewindBuffer', 'rewindBuffer()'))).toMatch(/vertex-array\.ts:\d+ declares rewindBuffer\(gl\)$/);
    expect(disagreement(mark('VertexArray.setColor', 'setColor(r, g, b, a = 0)'))).toMatch(/declares setColor\(r, g, b, a = 1\)$/);
    expect(disagreement(mark('Transform.scaleM', 'scaleM(gl, sy, sx, sz)'))).toMatch(/has the parameters/);
    expect(disagreement(mark('Transform.constructor', 'new Transform(gl)'))).toMatch(/declares new Transform\(gl, program\)$/);
    expect(disagreement(mark('Transform.rotateM', 'rotateX(gl, angleDeg, x, y, z)'))).toMatch(/does not name rotateM/);
    expect(disagreement(mark('Mat4.multiply', 'm.multiply(a, b)'))).toMatch(/static multiply on an object/);
    expect(disagreement(mark('Vec3.cross', 'Vec3.cross(v)'))).toMatch(/method of its objects/);
    expect(disagreement(mark('Vec3.w', 'v.w'))).toMatch(/no public Vec3\.w/);
    expect(disagreement(mark('Vec3.x', 'v.y'))).toMatch(/is not the field x/);
    expect(disagreement(mark('Mat4.ortho', 'ortho(…)'))).toMatch(/is no TypeScript expression/);
    expect(disagreement(mark('Transform.rotateM', 'rotateM(phi, 0, 0, 1)', 'call'))).toMatch(/passes 4 arguments \(gl first\)/);
    expect(disagreement(mark('Transform.rotateM', 'rotateM(gl, phi, 0, 0, 1)', 'call'))).toBeUndefined();
    expect(disagreement(mark('VertexArray.setColor', 'setColor(1, 0, 0)', 'call'))).toBeUndefined();   // a has its default
    expect(disagreement(mark('Mat4.translate', 'Mat4.translate(v)', 'call'))).toBeUndefined();         // the other overload
  });

  it('sections 1.8.x write no call or signature of these classes without its mark', () => {
    const text = readChapterText(root, 'ch1')!;
    const part = text.source.slice(text.source.indexOf('<section id="s-1-8"'), text.source.indexOf('<section id="s-1-9"'));
    const doc = new DOMParser().parseFromString(part, 'text/html');
    const members = new Set([...declared.values()].filter((d) => d.kind !== 'property').map((d) => (d.kind === 'constructor' ? d.key.split('.')[0]! : d.key.split('.').pop()!)));
    const unmarked = [...doc.querySelectorAll('code:not([data-signature]):not([data-call])')]
      // a listing, and in an Erratum box the notes' own Java, which the box quotes to correct it
      .filter((c) => !c.closest('pre') && !(c.closest('aside.erratum') && /\bGL3\b|objsys|programId/.test(c.textContent ?? '')))
      .map((c) => c.textContent ?? '')
      .filter((t) => { const w = parseWritten(t); return typeof w !== 'string' && w.args !== undefined && members.has(w.name); });
    expect(unmarked).toEqual([]);
    expect(doc.querySelectorAll('code[data-signature], code[data-call]').length).toBe(marks.filter((m) => m.written.includes('08-jogl-programme')).length);
  });
});

describe('the build links a mark to its member on the Quelltext page', () => {
  const opts = (): ChapterOptions => ({
    file: 'text.html', chapterNumber: 1, missingDemo: 'error', warn: () => {}, demoSource: () => undefined,
    sourceAnchor: (name) => site.quelltext!.members.get(name),
  });

  it('<code data-signature> and <code data-call> become links to the member, the mark is recorded', () => {
    const r = processChapter('<p>Mit <code data-signature="Transform.rotateM">rotateM(gl, angleDeg, x, y, z)</code> und <code data-call="Vec3.x" class="c">v.x &lt; 1</code>.</p>', opts());
    expect(r.html).toBe('<p>Mit <a href="../quelltext.html#quelltext-transform-rotateM"><code>rotateM(gl, angleDeg, x, y, z)</code></a> und <a href="../quelltext.html#quelltext-vec3-x"><code class="c">v.x &lt; 1</code></a>.</p>');
    expect(r.signatures).toEqual([
      { name: 'Transform.rotateM', kind: 'signature', text: 'rotateM(gl, angleDeg, x, y, z)', written: 'text.html:1' },
      { name: 'Vec3.x', kind: 'call', text: 'v.x < 1', written: 'text.html:1' },
    ]);
    expect(site.quelltext!.members.get('Vec3.constructor')).toBe('quelltext-vec3-constructor');
    expect(site.quelltext!.members.get('initShaders')).toBe('quelltext-shaders-initShaders');
  });

  it.each([
    ['<code data-signature="Transform.rotatM">rotatM()</code>', /^text\.html:2: data-signature="Transform\.rotatM": the Quelltext page has no public Transform\.rotatM/],
    ['<code data-signature="rotate M">x</code>', /^text\.html:2: data-signature="rotate M" must name a member/],
    ['<code data-call="Transform.resetM"><em>resetM</em>(gl)</code>', /^text\.html:2: data-call="Transform\.resetM": the code is plain text/],
    ['<code data-call="Transform.resetM" data-signature="Transform.resetM">resetM(gl)</code>', /^text\.html:2: <code> with both/],
  ])('fails the build with file and line: %s', (src, message) => {
    expect(() => processChapter(`<p>x</p>\n${src}`, opts())).toThrow(message);
  });

  it('the Quelltext page knows the fields of a constructor written one a line (Vec3.x), private ones not in its index', () => {
    const src = ['export class P {', '  constructor(', '    readonly x: number,', '    private readonly y: number,', '    z: number,', '  ) {}', '  get(): number { return 1; }', '}'].join('\n');
    expect(membersOf(src).map((m) => [m.owner ?? '', m.name, m.line, m.isPrivate])).toEqual([
      ['', 'P', 1, false], ['P', 'constructor', 2, false], ['P', 'x', 3, false], ['P', 'y', 4, true], ['P', 'get', 7, false],
    ]);
    expect(declarationsOf('p.ts', src).get('P.x')).toMatchObject({ kind: 'property', at: 'p.ts:3' });
    expect(declarationsOf('p.ts', src).has('P.y')).toBe(false);
  });
});
