// A formula of a built page (Temml's MathML) as the text a search snippet shows: as the page
// shows it, in Unicode where Unicode has the characters (x⃗′, ℝⁿ, x₁, e⁻⁽ᵈᶻ⁾², cos φ), and a
// script it cannot write (x_left, ℝ^{m×n}) between the markers of search-terms.ts, which the
// search dialog sets as <sub>/<sup>. Never TeX: no ^, _ or invisible operators.
import { subEnd, subStart, supEnd, supStart } from '../search-terms.ts';

const superscripts: Readonly<Record<string, string>> = {
  0: '⁰', 1: '¹', 2: '²', 3: '³', 4: '⁴', 5: '⁵', 6: '⁶', 7: '⁷', 8: '⁸', 9: '⁹', '+': '⁺', '−': '⁻', '-': '⁻', '=': '⁼', '(': '⁽', ')': '⁾',
  a: 'ᵃ', b: 'ᵇ', c: 'ᶜ', d: 'ᵈ', e: 'ᵉ', f: 'ᶠ', g: 'ᵍ', h: 'ʰ', i: 'ⁱ', j: 'ʲ', k: 'ᵏ', l: 'ˡ', m: 'ᵐ', n: 'ⁿ', o: 'ᵒ', p: 'ᵖ', r: 'ʳ',
  s: 'ˢ', t: 'ᵗ', u: 'ᵘ', v: 'ᵛ', w: 'ʷ', x: 'ˣ', y: 'ʸ', z: 'ᶻ', T: 'ᵀ', β: 'ᵝ', γ: 'ᵞ', δ: 'ᵟ', φ: 'ᵠ', θ: 'ᶿ',
};
const subscripts: Readonly<Record<string, string>> = {
  0: '₀', 1: '₁', 2: '₂', 3: '₃', 4: '₄', 5: '₅', 6: '₆', 7: '₇', 8: '₈', 9: '₉', '+': '₊', '−': '₋', '-': '₋', '=': '₌', '(': '₍', ')': '₎',
  a: 'ₐ', e: 'ₑ', h: 'ₕ', i: 'ᵢ', j: 'ⱼ', k: 'ₖ', l: 'ₗ', m: 'ₘ', n: 'ₙ', o: 'ₒ', p: 'ₚ', r: 'ᵣ', s: 'ₛ', t: 'ₜ', u: 'ᵤ', v: 'ᵥ', x: 'ₓ',
  β: 'ᵦ', γ: 'ᵧ', φ: 'ᵩ',
};
/** Characters that are scripts already (a script inside a script) stay as they are. */
const alreadyUp = new Set(Object.values(superscripts));
const alreadyDown = new Set(Object.values(subscripts));
/** Accents over a letter, as combining characters. */
const accents: Readonly<Record<string, string>> = { '→': '\u20d7', 'ˆ': '\u0302', '^': '\u0302', '‾': '\u0304', '¯': '\u0304', '~': '\u0303', '˜': '\u0303', '˙': '\u0307' };
/** Relations get a space on each side, as on the page; separators one after. */
const relations = new Set(['=', '≈', '≠', '≤', '≥', '<', '>', '∈', '→', '↦', '⟺', '⇔', '⇒', '⟼', '≡', '∼', ':']);
const markers = new RegExp(`[${supStart}${supEnd}${subStart}${subEnd}]`, 'g');

/** A script as Unicode characters where every character has one and it is short; else between markers. */
function script(raw: string, table: Readonly<Record<string, string>>, already: ReadonlySet<string>, start: string, end: string): string {
  const text = raw.trim();
  const chars = [...text.replace(/\s+/g, '')];
  const letters = chars.filter((c) => /\p{L}/u.test(c) && !already.has(c)).length;
  const mapped = chars.map((c) => (already.has(c) ? c : table[c]));
  if (letters <= 2 && mapped.every((c) => c !== undefined)) return mapped.join('');
  return `${start}${text.replace(markers, '')}${end}`;
}

/** Is the text of a numerator, denominator or radicand one piece, or does it need brackets? */
const onePiece = (text: string): boolean => {
  const core = text.replace(/^√/, '').replace(/^\|(.+)\|$/, '$1');
  return [...core].length <= 1 || /^[\p{L}\p{N}\u0300-\u036f\u20d7′″⁰-⁹₀-₉ᵃ-ᶿ]+$/u.test(core);
};
const bracketed = (text: string): string => (onePiece(text) ? text : `(${text})`);

/** The formula `node` (a <math> element or any part of it) as text. */
export function mathText(node: Element): string {
  return part(node).replace(/[\u2061-\u2064]/g, '').replace(/′′′/g, '‴').replace(/′′/g, '″').replace(/\s+/g, ' ').trim();
}

function part(node: Element): string {
  const tag = node.localName;
  const kids = [...node.children];
  const at = (i: number): string => (kids[i] ? part(kids[i]!) : '');
  switch (tag) {
    case 'msup': {
      const up = at(1).trim();
      if (/^[′″‴]+$/.test(up)) return at(0) + up.replace(/′′′/g, '‴').replace(/′′/g, '″');
      if (up === '∘') return `${at(0)}°`;
      return at(0) + script(up, superscripts, alreadyUp, supStart, supEnd);
    }
    case 'msub': return at(0) + script(at(1), subscripts, alreadyDown, subStart, subEnd);
    case 'msubsup': case 'munderover':
      return at(0) + script(at(1), subscripts, alreadyDown, subStart, subEnd) + script(at(2), superscripts, alreadyUp, supStart, supEnd);
    case 'munder': return at(0) + script(at(1), subscripts, alreadyDown, subStart, subEnd);
    case 'mover': {
      const accent = accents[(kids[1]?.textContent ?? '').trim()];
      return accent ? at(0) + accent : at(0) + script(at(1), superscripts, alreadyUp, supStart, supEnd);
    }
    case 'menclose': return (node.getAttribute('notation') ?? '').includes('top') ? [...at(0)].map((c) => `${c}\u0304`).join('') : kids.map(part).join('');
    case 'mfrac': return `${bracketed(at(0).trim())}/${bracketed(at(1).trim())}`;
    case 'msqrt': return `√${bracketed(kids.map(part).join('').trim())}`;
    case 'mroot': return `${script(at(1), superscripts, alreadyUp, supStart, supEnd)}√${bracketed(at(0).trim())}`;
    case 'mtable': return [...node.querySelectorAll(':scope > mtr')].map((row) => [...row.children].map((cell) => part(cell).trim()).join(' ')).join('; ');
    case 'mspace': return /^0(\.0*)?(em|ex|pt)?$/.test(node.getAttribute('width') ?? '0') ? '' : ' ';
    case 'mo': {
      const op = (node.textContent ?? '').trim();
      if (node.getAttribute('separator') === 'true') return `${op} `;
      return relations.has(op) ? ` ${op} ` : op;
    }
    default:
      return kids.length === 0 ? (node.textContent ?? '') : kids.map(part).join('');
  }
}
