// The search over the whole book, loaded only when the reader opens it: the index the build
// wrote from the built pages (suche/index.json, plugin.ts), searched with MiniSearch in this
// page. What the reader types is only ever text: results are built from elements and text nodes.
import MiniSearch, { type SearchResult } from 'minisearch';
import './search.css';
import { searchTerm, searchWords, snippet, subEnd, subStart, supEnd, supStart } from './search-terms';

interface Entry {
  readonly url: string;
  readonly where: string;
  readonly title: string;
  readonly label: string;
  readonly text: string;
}

const maxResults = 40;

/** The site's root URL: the page header's title links to index.html there. */
function siteRoot(doc: Document): URL {
  const home = doc.querySelector<HTMLAnchorElement>('a.site-title');
  return new URL('.', home?.href ?? doc.baseURI);
}

let loading: Promise<{ index: MiniSearch; entries: Entry[] }> | undefined;

function loadIndex(doc: Document): Promise<{ index: MiniSearch; entries: Entry[] }> {
  loading ??= (async () => {
    const response = await fetch(new URL('suche/index.json', siteRoot(doc)));
    if (!response.ok) throw new Error(`${response.status}`);
    const data = (await response.json()) as { entries?: unknown };
    if (!Array.isArray(data.entries)) throw new Error('no entries');
    const entries = (data.entries as Entry[]).filter((e) => typeof e?.url === 'string' && typeof e.text === 'string');
    const index = new MiniSearch({
      fields: ['nr', 'title', 'label', 'text'],
      tokenize: searchWords,
      processTerm: searchTerm,
      searchOptions: {
        boost: { nr: 2, title: 3, label: 2 },
        prefix: (term) => term.length >= 3,
        fuzzy: (term) => (term.length >= 6 ? 0.15 : false),
        combineWith: 'AND',
        // a glossary line is short and so scores high for its word; the text that explains it first
        boostDocument: (id) => (entries[id as number]?.where === 'Glossar' ? 0.3 : 1),
      },
    });
    index.addAll(entries.map((e, id) => ({ id, nr: e.where.split(' · ')[1] ?? '', title: e.title, label: e.label, text: e.text })));
    return { index, entries };
  })();
  loading.catch(() => { loading = undefined; });   // a later attempt may succeed (network back)
  return loading;
}

interface SearchView {
  readonly dialog: HTMLDialogElement;
  readonly input: HTMLInputElement;
  readonly status: HTMLElement;
  readonly results: HTMLOListElement;
}

let view: SearchView | undefined;

function element<K extends keyof HTMLElementTagNameMap>(doc: Document, tag: K, props: Partial<HTMLElementTagNameMap[K]> = {}): HTMLElementTagNameMap[K] {
  return Object.assign(doc.createElement(tag), props);
}

function buildView(doc: Document): SearchView {
  const dialog = element(doc, 'dialog', { className: 'search-dialog' });
  dialog.setAttribute('aria-labelledby', 'search-title');
  const head = element(doc, 'div', { className: 'search-head' });
  const title = element(doc, 'h2', { id: 'search-title', textContent: 'Im Buch suchen' });
  const close = element(doc, 'button', { type: 'button', className: 'search-close', textContent: 'Schliessen' });
  close.addEventListener('click', () => closeDialog(dialog));
  head.append(title, close);
  const form = element(doc, 'form', { className: 'search-form' });
  form.setAttribute('role', 'search');
  const label = element(doc, 'label', { htmlFor: 'search-input', textContent: 'Suchbegriffe' });
  const input = element(doc, 'input', { type: 'search', id: 'search-input', autocomplete: 'off', spellcheck: false });
  input.setAttribute('aria-describedby', 'search-hint search-status');
  input.setAttribute('aria-controls', 'search-results');
  const hint = element(doc, 'p', { id: 'search-hint', className: 'search-hint', textContent: 'Sucht in allen Kapiteln, Abbildungen, Aufgaben, im Glossar und in der Literatur. Pfeiltasten wählen einen Treffer, Enter öffnet ihn.' });
  form.append(label, input, hint);
  const status = element(doc, 'p', { id: 'search-status', className: 'search-status' });
  status.setAttribute('role', 'status');
  const results = element(doc, 'ol', { id: 'search-results', className: 'search-results' });
  results.setAttribute('aria-label', 'Treffer');
  dialog.append(head, form, status, results);
  doc.body.append(dialog);

  form.addEventListener('submit', (event) => {
    event.preventDefault();
    results.querySelector('a')?.click();
  });
  input.addEventListener('input', () => void show(doc, input.value));
  // Arrow keys move between the field and the hits.
  dialog.addEventListener('keydown', (event) => {
    if (event.key === 'Escape') closeDialog(dialog);   // a modal dialog does this itself
    if (event.key !== 'ArrowDown' && event.key !== 'ArrowUp') return;
    const links = [...results.querySelectorAll('a')];
    if (links.length === 0) return;
    const at = links.indexOf(doc.activeElement as HTMLAnchorElement);
    const next = event.key === 'ArrowDown' ? Math.min(at + 1, links.length - 1) : at - 1;
    event.preventDefault();
    (next < 0 ? input : links[next]!).focus();
  });
  // A hit on this very page: the dialog closes and the browser goes to the place.
  results.addEventListener('click', (event) => {
    if ((event.target as Element).closest('a')) closeDialog(dialog);
  });
  return { dialog, input, status, results };
}

let shown = 0;

async function show(doc: Document, query: string): Promise<void> {
  const v = view!;
  const ticket = ++shown;
  const words = searchWords(query).filter((w) => searchTerm(w) !== null);
  if (words.length === 0) {
    v.results.replaceChildren();
    v.status.textContent = query.trim() ? 'Bitte ein aussagekräftigeres Wort eingeben.' : '';
    return;
  }
  let loaded: Awaited<ReturnType<typeof loadIndex>>;
  try {
    if (!loading) v.status.textContent = 'Das Suchverzeichnis wird geladen …';
    loaded = await loadIndex(doc);
  } catch {
    if (ticket === shown) v.status.textContent = 'Das Suchverzeichnis konnte nicht geladen werden. Bitte später noch einmal versuchen.';
    return;
  }
  if (ticket !== shown) return;   // the reader has typed on meanwhile
  const hits: SearchResult[] = loaded.index.search(query);
  const root = siteRoot(doc);
  const items = hits.slice(0, maxResults).map((hit) => resultItem(doc, loaded.entries[hit.id as number]!, new Set(hit.terms), root));
  v.results.replaceChildren(...items);
  const shownPart = hits.length > maxResults ? `, die ersten ${maxResults} angezeigt` : '';
  v.status.textContent = hits.length === 0 ? `Keine Treffer für «${query.trim()}».`
    : `${hits.length} Treffer für «${query.trim()}»${shownPart}.`;
}

function resultItem(doc: Document, entry: Entry, terms: Set<string>, root: URL): HTMLLIElement {
  const item = element(doc, 'li');
  const link = element(doc, 'a', { href: new URL(entry.url, root).href });
  link.append(element(doc, 'span', { className: 'search-where', textContent: entry.where }), ' ');
  link.append(element(doc, 'span', { className: 'search-title', textContent: entry.title }));
  if (entry.label) link.append(' – ', element(doc, 'span', { className: 'search-label', textContent: entry.label }));
  const text = element(doc, 'p', { className: 'search-snippet' });
  for (const part of snippet(entry.text, terms)) {
    if (part.kind === 'hit') text.append(element(doc, 'mark', { textContent: part.text }));
    else if (part.kind === 'formula') text.append(formula(doc, part.text));
    else text.append(part.text);
  }
  item.append(link, text);
  return item;
}

const scriptPattern = new RegExp(`${supStart}([^${supEnd}]*)${supEnd}|${subStart}([^${subEnd}]*)${subEnd}`, 'g');

/** A formula's text as the index has it: Unicode, and the scripts Unicode cannot write as <sup>/<sub> (text, never markup). */
function formula(doc: Document, text: string): HTMLSpanElement {
  const span = element(doc, 'span', { className: 'search-formula' });
  let last = 0;
  for (const m of text.matchAll(scriptPattern)) {
    span.append(text.slice(last, m.index));
    span.append(m[1] !== undefined ? element(doc, 'sup', { textContent: m[1] }) : element(doc, 'sub', { textContent: m[2] ?? '' }));
    last = m.index + m[0].length;
  }
  span.append(text.slice(last));
  return span;
}

/** Closed, and the 'close' event sent, also where <dialog> is only an element (before Safari 15.4). */
function closeDialog(dialog: HTMLDialogElement): void {
  if (typeof dialog.close === 'function') {
    dialog.close();
  } else if (dialog.hasAttribute('open')) {
    dialog.removeAttribute('open');
    dialog.dispatchEvent(new Event('close'));
  }
}

/** Open the search (building it on first use); closing it returns the focus to `opener`. */
export function openSearch(doc: Document, opener?: HTMLElement | null): void {
  view ??= buildView(doc);
  const { dialog, input } = view;
  if (!dialog.open) {
    if (typeof dialog.showModal === 'function') dialog.showModal();
    else dialog.setAttribute('open', '');
    dialog.addEventListener('close', () => opener?.focus(), { once: true });
  }
  input.focus();
  input.select();
  void loadIndex(doc).catch(() => undefined);   // fetch while the reader types
}
