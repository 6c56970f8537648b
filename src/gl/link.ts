// A figure's state in the page link: every control (and what a demo saves of its own) that is
// not at its initial value, as query parameters `<figure id>.<name>=<value>`, e.g.
//   kapitel/5.html?fig-kamera.azimut=30&fig-kamera.elevation=-12.5#fig-kamera
// Names are the controls' German labels slugged (slug); values are written by kind (encode):
// numbers as JavaScript writes them, on/off as `an`/`aus`, a choice as its value, a matrix as
// rows joined by `~` of entries joined by `_` (`1_0~0_1`), a point as `x_y_z`. Nothing here
// touches the DOM: demo.ts reads and writes the page's address. See docs/figure-links.md.

/** One thing of a figure that a link carries: a control, a dragged point, a demo's own state. */
export interface LinkPart {
  /** Unique within the figure, as it stands in the link (slug of the label). */
  readonly key: string;
  /** The current state as link text; equal to `initial` when there is nothing to carry. */
  save(): string;
  /** The state at the start, as link text. */
  readonly initial: string;
  /** Takes a state from a link; false (or a throw) when the text cannot be used. */
  load(text: string): boolean;
}

const GREEK: Record<string, string> = {
  α: 'alpha', β: 'beta', γ: 'gamma', δ: 'delta', ε: 'epsilon', ζ: 'zeta', η: 'eta', θ: 'theta', ι: 'iota',
  κ: 'kappa', λ: 'lambda', μ: 'mu', ν: 'nu', ξ: 'xi', π: 'pi', ρ: 'rho', σ: 'sigma', τ: 'tau', υ: 'ypsilon',
  φ: 'phi', ϕ: 'phi', χ: 'chi', ψ: 'psi', ω: 'omega',
};

/** A label as a link name: 'Seitenlänge s' -> 'seitenlaenge-s', 'Winkel φ (Grad)' -> 'winkel-phi-grad'. */
export function slug(label: string): string {
  return label
    .toLowerCase()
    .replace(/[äöüß]/g, (c) => ({ ä: 'ae', ö: 'oe', ü: 'ue', ß: 'ss' })[c]!)
    .replace(/[α-ωϕ]/g, (c) => `-${GREEK[c] ?? ''}-`)
    .normalize('NFKD')
    .replace(/[\u0300-\u036f]/g, '')      // accents taken off their letters
    .replace(/[^a-z0-9]+/g, '-')
    .replace(/^-+|-+$/g, '') || 'wert';
}

/** The kinds of value a link carries. */
export type LinkValue = string | number | boolean | readonly number[] | readonly (readonly number[])[];

/** A control's value as link text, by its kind; undefined for a kind links do not carry. */
export function encode(value: unknown): string | undefined {
  if (typeof value === 'number') return Number.isFinite(value) ? String(value) : undefined;
  if (typeof value === 'boolean') return value ? 'an' : 'aus';
  if (typeof value === 'string') return value;
  if (isNumberRows(value)) return value.map((row) => row.map(String).join('_')).join('~');
  if (isNumberList(value)) return value.map(String).join('_');
  return undefined;
}

/**
 * Link text back to a value of the same kind as `like` (the control's current value): a
 * matrix or point of the same shape. undefined when the text is not such a value.
 */
export function decode(text: string, like: unknown): unknown {
  if (typeof like === 'number') return number(text);
  if (typeof like === 'boolean') return text === 'an' ? true : text === 'aus' ? false : undefined;
  if (typeof like === 'string') return text;
  if (isNumberRows(like)) {
    const rows = text.split('~').map((r) => r.split('_').map(number));
    const fits = rows.length === like.length && rows.every((r, i) => r.length === like[i]!.length && r.every((x) => x !== undefined));
    return fits ? rows : undefined;
  }
  if (isNumberList(like)) {
    const list = text.split('_').map(number);
    return list.length === like.length && list.every((x) => x !== undefined) ? list : undefined;
  }
  return undefined;
}

/** A number as links write it (also with a German decimal comma); undefined for anything else. */
function number(text: string): number | undefined {
  const t = text.trim().replace(',', '.');
  if (!/^[-+]?(\d+\.?\d*|\.\d+)(e[-+]?\d+)?$/i.test(t)) return undefined;
  const n = Number(t);
  return Number.isFinite(n) ? n : undefined;
}

function isNumberList(v: unknown): v is readonly number[] {
  return Array.isArray(v) && v.length > 0 && v.every((x) => typeof x === 'number' && Number.isFinite(x));
}

function isNumberRows(v: unknown): v is readonly (readonly number[])[] {
  return Array.isArray(v) && v.length > 0 && v.every(isNumberList);
}

/** The query parameters of figure `id` that differ from their initial state, in part order. */
export function linkParams(id: string, parts: readonly LinkPart[]): [string, string][] {
  const out: [string, string][] = [];
  for (const p of parts) {
    const text = p.save();
    if (text !== p.initial) out.push([`${id}.${p.key}`, text]);
  }
  return out;
}

/**
 * Writes parameters as a query string (`?a.b=1&...`), escaping only what a query must escape,
 * so that `-`, `.`, `_`, `~` and `,` stay readable; a parameter without a value stays one.
 */
export function queryString(params: readonly [string, string][]): string {
  if (params.length === 0) return '';
  const esc = (s: string) => encodeURIComponent(s).replace(/%2C/gi, ',');
  return `?${params.map(([k, v]) => (v === '' ? esc(k) : `${esc(k)}=${esc(v)}`)).join('&')}`;   // '?test', not '?test='
}

/**
 * Applies the parameters of figure `id` from a query string to its parts. Never throws: a name
 * no part has, a value a part refuses, text that is not even a query: all are counted as not
 * taken. A number out of range is taken clamped (by the part).
 * @returns how many of the figure's parameters were taken and how many were not
 */
export function applyLink(id: string, search: string, parts: readonly LinkPart[]): { taken: number; refused: number } {
  let params: URLSearchParams;
  try {
    params = new URLSearchParams(search);
  } catch {
    return { taken: 0, refused: 0 };
  }
  const prefix = `${id}.`;
  let taken = 0;
  let refused = 0;
  const seen = new Set<string>();
  for (const [name, text] of params) {
    if (!name.startsWith(prefix)) continue;
    const key = name.slice(prefix.length);
    const part = parts.find((p) => p.key === key);
    let ok = false;
    if (part && !seen.has(key)) {
      try {
        ok = part.load(text);
      } catch {
        ok = false;
      }
    }
    seen.add(key);
    if (ok) taken++;
    else refused++;
  }
  return { taken, refused };
}
