import type { Plugin } from 'vite';

/** Build-time page assembly (site shell, KaTeX, glossary). Placeholder until the site issue lands. */
export function sitePages(): Plugin {
  return { name: 'site-pages' };
}
