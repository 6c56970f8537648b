// The page "Quelltext" (quelltext.html): the helper classes of 1.8 as they are, each file read at
// build time and shown as a listing with line numbers. Every line has an anchor
// (`#quelltext-transform-12`), and every class, function and method one by its name
// (`#quelltext-transform-pushM`, `#quelltext-mat4-lookAt`), so the chapter text links straight to it.
import { escapeHtml, SiteBuildError } from './html.ts';
import { lineCount, listingCode } from './listing.ts';
import { renderMath } from './math.ts';

export interface SourceFile {
  /** Path from the project root. */
  readonly file: string;
  /** Heading of its part of the page, e.g. 'Transform'. */
  readonly title: string;
  /** Anchor of its part: `quelltext-<slug>`; its lines and members are `quelltext-<slug>-…`. */
  readonly slug: string;
  /** The section of chapter 1 that explains it. */
  readonly section: string;
  /** One German sentence (HTML, may contain `$…$`): what the file holds. */
  readonly about: string;
}

/** The files of the page, in the order of 1.8: the shaders, VertexArray, Transform, the math classes. */
export const sourceFiles: readonly SourceFile[] = [
  {
    file: 'src/gl/shaders.ts', title: 'MyShaders und initShaders', slug: 'shaders', section: '1.8.1',
    about: 'Die Standard-Shader als Texte und <code>initShaders</code>, das einen Vertex- und einen Fragment-Shader compiliert, zu einem Programm linkt und bei einem Fehler das Protokoll des Treibers mit den betroffenen Quellzeilen meldet.',
  },
  {
    file: 'src/gl/vertex-array.ts', title: 'VertexArray', slug: 'vertex-array', section: '1.8.2',
    about: 'Der Vertex-Array mit Position, Farbe, Normale und Textur-Koordinaten jedes Vertex, der Buffer auf der Grafikkarte und das Zeichnen.',
  },
  {
    file: 'src/gl/transform.ts', title: 'Transform', slug: 'transform', section: '1.8.4',
    about: 'Die Matrizen $M$, $V$ und $P$, die Lichtquelle und die Beleuchtungsparameter; jede Methode gibt ihre Werte sofort an die Shader weiter.',
  },
  {
    file: 'src/math/vec3.ts', title: 'Vec3', slug: 'vec3', section: '1.8.7',
    about: 'Vektoren im Raum: Summe, Vielfaches, Länge, Normierung, Skalar- und Vektorprodukt.',
  },
  {
    file: 'src/math/vec4.ts', title: 'Vec4', slug: 'vec4', section: '1.8.7',
    about: 'Vektoren mit vier Komponenten, die homogenen Koordinaten von Punkten ($w = 1$) und Richtungen ($w = 0$).',
  },
  {
    file: 'src/math/mat3.ts', title: 'Mat3', slug: 'mat3', section: '1.8.7',
    about: 'Matrizen $3 \\times 3$: Produkt, Transponierte, Determinante, Inverse und die Drehungen im Raum.',
  },
  {
    file: 'src/math/mat4.ts', title: 'Mat4', slug: 'mat4', section: '1.8.7',
    about: 'Matrizen $4 \\times 4$ für homogene Koordinaten und die Transformationsmatrizen, die <code>Transform</code> verwendet: Translation, Drehung, Skalierung, <code>lookAt</code>, <code>ortho</code> und <code>perspective</code>.',
  },
];

/** A named place in a TypeScript file: a class, a function, a method, where its comment starts. */
export interface Member {
  readonly name: string;
  /** The class it belongs to, for methods and class constants. */
  readonly owner: string | undefined;
  /** The line of its declaration. */
  readonly line: number;
  /** The line its anchor stands on: the first line of the comment right above it, or the declaration. */
  readonly anchorLine: number;
  readonly isPrivate: boolean;
}

const modifiers = String.raw`(?:(?:public|private|protected|static|readonly|override|async|abstract|declare|get|set)\s+)*`;
const topLevelRe = /^(?:export\s+)?(?:default\s+)?(?:declare\s+)?(?:abstract\s+)?(?:async\s+)?(class|function\*?|interface|type|enum|const|let)\s+([A-Za-z_$][\w$]*)/;
const methodRe = new RegExp(String.raw`^  (${modifiers})(constructor|[A-Za-z_$][\w$]*)\s*(?:<[^>]*>)?\(`);
const constantRe = new RegExp(String.raw`^  ((?:(?:public|private|protected|readonly)\s+)*static\s+(?:readonly\s+)?)([A-Za-z_$][\w$]*)\s*[=:]`);
/** A parameter property of a constructor whose parameters stand one a line: `    readonly x: number,`. */
const parameterPropertyRe = /^    ((?:(?:public|private|protected|readonly|override)\s+)+)([A-Za-z_$][\w$]*)\s*[?:]/;

/**
 * The classes, functions, methods and class constants of a TypeScript source, found by the shape
 * of our code: top-level declarations at column 0, members two spaces in, and the parameter
 * properties of a constructor written one a line (`readonly x: number`, the fields of Vec3).
 * Overloads and a name used twice count once, at the first.
 */
export function membersOf(source: string): Member[] {
  const lines = source.split('\n');
  const found: Member[] = [];
  const seen = new Set<string>();
  let owner: string | undefined;
  let inConstructorParameters = false;
  const commentStart = (index: number): number => {
    let j = index;
    while (j > 0 && /^\s*(\/\/|\/\*\*?|\*)/.test(lines[j - 1]!)) j--;
    return j + 1;
  };
  lines.forEach((text, index) => {
    if (/^}/.test(text)) owner = undefined;
    const top = topLevelRe.exec(text);
    let name: string | undefined;
    let isPrivate = false;
    let memberOf: string | undefined;
    if (top) {
      const [, kind, topName] = top;
      const exported = /^export\b/.test(text);
      if (kind === 'class' || /^function/.test(kind!) || exported) name = topName;
      isPrivate = !exported;
      if (kind === 'class' && !/}\s*$/.test(text)) owner = topName;
    } else if (owner !== undefined && inConstructorParameters) {
      if (/^  \)/.test(text)) inConstructorParameters = false;
      const p = parameterPropertyRe.exec(text);
      if (p) {
        name = p[2];
        memberOf = owner;
        isPrivate = /\b(private|protected)\b/.test(p[1]!);
      }
    } else if (owner !== undefined) {
      const m = methodRe.exec(text) ?? constantRe.exec(text);
      if (m) {
        name = m[2];
        memberOf = owner;
        isPrivate = /\b(private|protected)\b/.test(m[1]!);
        if (name === 'constructor' && /\($/.test(text)) inConstructorParameters = true;
      }
    }
    if (name === undefined) return;
    const key = memberOf === undefined ? name : `${memberOf}.${name}`;
    if (seen.has(key)) return;
    seen.add(key);
    found.push({ name, owner: memberOf, line: index + 1, anchorLine: commentStart(index), isPrivate });
  });
  return found;
}

export interface QuelltextPage {
  /** The content of <main>. */
  readonly html: string;
  /** Every anchor of the page with the text an empty link to it is given. */
  readonly labels: Map<string, string>;
  /**
   * The anchor of every public class, function and member by the name a chapter's signature mark
   * gives it (`data-signature="Transform.rotateM"`, `Vec3.constructor`, `Vec3.x`, `initShaders`).
   */
  readonly members: Map<string, string>;
}

/** The anchor of a member: `quelltext-transform-pushM`; a name used in two classes of one file gets its class too. */
function memberId(file: SourceFile, member: Member, members: readonly Member[]): string {
  const clash = members.some((o) => o !== member && o.name === member.name);
  return clash && member.owner !== undefined
    ? `quelltext-${file.slug}-${member.owner}-${member.name}`
    : `quelltext-${file.slug}-${member.name}`;
}

function memberLabel(member: Member): string {
  if (member.owner === undefined) return member.name;
  return member.name === 'constructor' ? `new ${member.owner}` : `${member.owner}.${member.name}`;
}

/**
 * The page's content. `read` gives the text of a file of the project (undefined if it is
 * missing, which fails the build).
 */
export function quelltextPage(read: (path: string) => string | undefined, files: readonly SourceFile[] = sourceFiles): QuelltextPage {
  const labels = new Map<string, string>();
  const marks = new Map<string, string>();
  const parts: string[] = [];
  const listings: string[] = [];
  for (const f of files) {
    const source = read(f.file);
    if (source === undefined) throw new SiteBuildError('src/site/build/quelltext.ts', undefined, `the Quelltext page shows ${f.file}, which does not exist`);
    const base = f.file.split('/').pop()!;
    const id = `quelltext-${f.slug}`;
    labels.set(id, `Quelltext von ${f.title}`);
    const lines = lineCount(source);
    for (let n = 1; n <= lines; n++) labels.set(`${id}-${n}`, `${base}, Zeile ${n}`);
    const members = membersOf(source);
    const anchors = new Map<number, string[]>();
    const index: string[] = [];
    for (const m of members) {
      const mid = memberId(f, m, members);
      if (labels.has(mid)) throw new SiteBuildError(f.file, m.line, `the anchor ${mid} is taken`);
      labels.set(mid, memberLabel(m));
      anchors.set(m.anchorLine, [...(anchors.get(m.anchorLine) ?? []), mid]);
      if (!m.isPrivate) {
        index.push(`<a href="#${mid}"><code>${escapeHtml(memberLabel(m))}</code></a>`);
        marks.set(m.owner === undefined ? m.name : `${m.owner}.${m.name}`, mid);
      }
    }
    listings.push(listingCode(source, 'ts', id, new Set(), anchors));
    parts.push(`<section class="source-file" id="${id}">
<h2>${escapeHtml(f.title)}</h2>
<p>${f.about} Erklärt in <a href="kapitel/1.html#s-${f.section.replace(/\./g, '-')}"></a>.</p>
<p class="source-members">${index.join(' ')}</p>
<figure class="listing" data-file="${escapeHtml(f.file)}"><figcaption><code>${escapeHtml(f.file)}</code>, ${lines} Zeilen</figcaption>\u0000listing${listings.length - 1}\u0000</figure>
</section>`);
  }
  const toc = files.map((f) => `<li><a href="#quelltext-${f.slug}">${escapeHtml(f.title)}</a></li>`).join('');
  const prose = `<h1>Quelltext</h1>
<p class="lead">Die Hilfsklassen aus <a href="kapitel/1.html#s-1-8"></a> vollständig: <code>initShaders</code>, <code>VertexArray</code>, <code>Transform</code> und die Klassen für Vektoren und Matrizen. Mit genau diesem TypeScript zeichnet jede Abbildung des Buches; die Kommentare im Code sind englisch.</p>
<p>Die GLSL-Shader stehen als Listings im Text: <a href="kapitel/1.html#listing-vshader0"><code>vShader0</code></a> und <a href="kapitel/1.html#listing-fshader0"><code>fShader0</code></a> in <a href="kapitel/1.html#s-1-8-1"></a>, <a href="kapitel/1.html#listing-vshader1"><code>vShader1</code></a> und <a href="kapitel/1.html#listing-fshader1"><code>fShader1</code></a> in <a href="kapitel/1.html#s-1-9"></a>.</p>
<nav class="source-index" aria-label="Dateien"><ul>${toc}</ul></nav>
${parts.join('\n')}`;
  const html = renderMath(prose, 'src/site/build/quelltext.ts').html
    .replace(/\u0000listing(\d+)\u0000/g, (_, i: string) => listings[Number(i)]!);
  return { html, labels, members: marks };
}
