// Where a chapter's text is written: `src/chapters/chN/text.html`, or, for a long chapter, the
// folder `src/chapters/chN/text/` with one file per top-level section (`01-koordinatensysteme.html`,
// the opening before the first section in `00-….html`). The parts are read in name order and
// joined into one text, which the build processes as if it were one file; a line of the joined
// text is mapped back to its part, so every message names the file the author edits.
import { existsSync, readdirSync, readFileSync, statSync } from 'node:fs';
import { resolve } from 'node:path';
import { SiteBuildError } from './html.ts';

export interface TextPart {
  /** Path from the project root, e.g. 'src/chapters/ch1/text/08-jogl-programme.html'. */
  readonly file: string;
  readonly source: string;
}

/** A place in a project file. */
export interface Place {
  readonly file: string;
  readonly line: number;
}

export interface ChapterText {
  /** The text in messages without a line: `text.html`'s path, or the folder `src/chapters/ch1/text/`. */
  readonly name: string;
  /** The files it is read from, in order. */
  readonly parts: readonly TextPart[];
  /** The whole text, the parts one after the other. */
  readonly source: string;
  /** The file and line of line `line` (1-based) of `source`. */
  readonly locate: (line: number) => Place;
}

/** The two places chapter `id`'s text may be written, from the project root. */
export const chapterTextPaths = (id: string): { file: string; folder: string } => ({
  file: `src/chapters/${id}/text.html`,
  folder: `src/chapters/${id}/text/`,
});

/** Join parts in the given order; a part not ending in a newline gets one, so no line belongs to two files. */
export function joinParts(name: string, parts: readonly TextPart[]): ChapterText {
  const starts: number[] = [];
  let source = '';
  let line = 1;
  for (const part of parts) {
    starts.push(line);
    const text = part.source === '' || part.source.endsWith('\n') ? part.source : `${part.source}\n`;
    source += text;
    line += text.split('\n').length - 1;
  }
  const locate = (at: number): Place => {
    let i = starts.length - 1;
    while (i > 0 && starts[i]! > at) i--;
    const part = parts[i];
    if (!part) return { file: name, line: at };
    return { file: part.file, line: at - starts[i]! + 1 };
  };
  return { name, parts, source, locate };
}

/**
 * Read chapter `id`'s text from the project at `root`, or undefined when it has none yet.
 * Having both forms, an empty folder, or a file in it not named `NN-….html` fails, named.
 */
export function readChapterText(root: string, id: string): ChapterText | undefined {
  const { file, folder } = chapterTextPaths(id);
  const hasFile = existsSync(resolve(root, file));
  const hasFolder = existsSync(resolve(root, folder)) && statSync(resolve(root, folder)).isDirectory();
  if (hasFile && hasFolder) {
    throw new SiteBuildError(file, undefined, `chapter ${id} has its text twice: here and in ${folder}; keep one (the folder splits a long text by its sections)`);
  }
  const read = (path: string): TextPart => ({ file: path, source: readFileSync(resolve(root, path), 'utf8') });
  if (hasFile) return joinParts(file, [read(file)]);
  if (!hasFolder) return undefined;
  // an editor's hidden files (.01-….html.swp) are not parts
  const names = readdirSync(resolve(root, folder)).filter((n) => !n.startsWith('.')).sort();
  // two digits first, so the name order is the order of the sections (10 after 09)
  const stray = names.find((n) => !/^\d\d-[a-z0-9-]+\.html$/.test(n));
  if (stray !== undefined) throw new SiteBuildError(`${folder}${stray}`, undefined, 'a part of a chapter text is named NN-section-title.html (00 for the opening, 01 for the first section …)');
  if (names.length === 0) throw new SiteBuildError(folder, undefined, 'the text folder is empty; write the sections as 01-….html, 02-….html …');
  return joinParts(folder, names.map((n) => read(`${folder}${n}`)));
}
