// The place last read: a chapter page remembers the section in view (storage.ts), the start page
// offers it back as "Weiterlesen: Kapitel 5, 5.3 …". What is stored is data: read back, it is
// checked and written into the page as text, never as markup.
import { forgetAll, forgetEvent, readStored, storedNames, writeStored } from './storage';

const placeKey = 'leseposition';

export interface ReadingPlace {
  readonly chapter: number;
  /** The section in view, e.g. { nr: '5.3', title: 'Bewegungen eines Koordinatensystems', id: 's-5-3' }; null before the first. */
  readonly section: { readonly nr: string; readonly title: string; readonly id: string } | null;
}

/** The stored place, or null when there is none or it is not one (an older format, tampered with). */
export function parsePlace(text: string | null): ReadingPlace | null {
  if (!text) return null;
  let value: unknown;
  try {
    value = JSON.parse(text);
  } catch {
    return null;
  }
  const v = value as { chapter?: unknown; section?: { nr?: unknown; title?: unknown; id?: unknown } | null };
  if (typeof v !== 'object' || v === null || !Number.isInteger(v.chapter) || (v.chapter as number) < 1) return null;
  const s = v.section;
  if (s === null || s === undefined) return { chapter: v.chapter as number, section: null };
  const ok = typeof s.nr === 'string' && /^\d+(\.\d+)*$/.test(s.nr) && typeof s.title === 'string' && s.title.length <= 200
    && typeof s.id === 'string' && /^[\w-]{1,80}$/.test(s.id);
  return ok ? { chapter: v.chapter as number, section: { nr: s.nr as string, title: s.title as string, id: s.id as string } } : null;
}

/** "Kapitel 5, 5.3 Bewegungen eines Koordinatensystems" (or "Kapitel 5"). */
export function placeText(place: ReadingPlace): string {
  return `Kapitel ${place.chapter}${place.section ? `, ${place.section.nr} ${place.section.title}` : ''}`;
}

/**
 * On a chapter page: remember the section the table of contents marks as being read. Call with
 * the TOC link of that section (undefined above the first section).
 */
export function rememberSection(doc: Document, link: HTMLAnchorElement | undefined): void {
  const chapter = Number(/^ch(\d+)$/.exec(doc.body.dataset.page ?? '')?.[1]);
  if (!Number.isInteger(chapter) || chapter < 1) return;
  const nr = link?.querySelector('.secnr')?.textContent?.trim() ?? '';
  const title = (link?.textContent ?? '').trim().slice(nr.length).trim();
  const place: ReadingPlace = { chapter, section: link && nr ? { nr, title, id: link.hash.slice(1) } : null };
  writeStored(placeKey, JSON.stringify(place));
}

/**
 * On the start page: "Weiterlesen" where the reader left off, and what the book remembers with a
 * way to forget it. Both stay hidden when nothing is stored.
 */
export function initReadingPlace(doc: Document): void {
  const offer = doc.querySelector<HTMLElement>('.continue-reading');
  const remembered = doc.querySelector<HTMLElement>('.remembered');
  if (!offer || !remembered) return;
  const place = parsePlace(readStored(placeKey));
  // The chapter's page as the chapter list links it: only chapters of this book are offered.
  const chapterLink = place && [...doc.querySelectorAll<HTMLAnchorElement>('.chapter-list a')]
    .find((a) => a.querySelector('.nr')?.textContent?.trim() === String(place.chapter));
  if (place && chapterLink) {
    const a = doc.createElement('a');
    a.href = `${chapterLink.getAttribute('href')}${place.section ? `#${place.section.id}` : ''}`;
    const lead = doc.createElement('strong');
    lead.textContent = 'Weiterlesen:';
    a.append(lead, ` ${placeText(place)}`);
    offer.replaceChildren(a);
    offer.hidden = false;
  }
  if (storedNames().length === 0) return;
  remembered.hidden = false;
  const button = remembered.querySelector<HTMLButtonElement>('button.forget-all')!;
  const status = remembered.querySelector<HTMLElement>('[role="status"]')!;
  button.addEventListener('click', () => {
    forgetAll(doc.defaultView ?? window);
    offer.hidden = true;
    offer.replaceChildren();
    button.disabled = true;
    status.textContent = 'Gelöscht: Farbschema, Leseposition und gelöste Aufgaben sind wieder wie beim ersten Besuch.';
  });
  doc.defaultView?.addEventListener(forgetEvent, () => { offer.hidden = true; });
}
