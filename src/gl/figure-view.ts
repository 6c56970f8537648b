// The elements a demo puts into its <figure>: the picture (the canvas and, in its place when
// something is wrong, a message), the controls, the key hint, the readouts, the status that
// screen readers hear, and the row of actions ("Zurücksetzen", "Link kopieren"). The page
// kept the picture's place free until the demo mounted (src/site/build/chapter.ts).
import { uid } from './controls';

export class FigureView {
  readonly body = div('demo-body');
  /** The positioned box around the canvas: the place for HTML overlays (labels.ts). */
  readonly stage = div('demo-stage');
  readonly canvas = document.createElement('canvas');
  readonly controls = div('demo-controls');
  readonly readouts = div('demo-readouts');
  readonly hint = div('demo-hint');
  /** The live description for screen readers. */
  readonly status = div('demo-status');
  private readonly message = div('demo-message');

  /** @param label - the canvas's accessible name; default the caption's text */
  constructor(readonly figure: HTMLElement, aspect: number, label?: string) {
    const canvas = this.canvas;
    canvas.className = 'demo-canvas';
    canvas.style.aspectRatio = String(aspect);
    canvas.setAttribute('role', 'img');
    canvas.setAttribute('aria-label', label ?? captionText(figure) ?? figure.dataset.demo ?? 'Abbildung');
    this.message.hidden = true;
    this.stage.append(canvas, this.message);
    this.hint.hidden = true;
    this.status.id = uid('demo-status');
    this.status.setAttribute('aria-live', 'polite');
    canvas.setAttribute('aria-describedby', this.status.id);
    this.body.append(this.stage, this.controls, this.hint, this.readouts, this.status);
    figure.insertBefore(this.body, figure.querySelector('figcaption'));
    removePlaceholder(figure);
  }

  /** Shows `text` (and a preformatted `detail`, e.g. a shader log) in the picture's place. */
  showMessage(text: string, className: string, detail?: string): void {
    this.message.replaceChildren(paragraph(text));
    if (detail) {
      const pre = document.createElement('pre');
      pre.textContent = detail;
      this.message.append(pre);
    }
    this.message.className = `demo-message ${className}`;
    this.message.hidden = false;
    this.canvas.hidden = true;
  }

  /** The row of "Zurücksetzen" and "Link kopieren", made when first asked for. */
  actions(): HTMLElement {
    let row = this.body.querySelector<HTMLElement>(':scope > .demo-actions');
    if (!row) {
      row = div('demo-actions');
      this.body.insertBefore(row, this.hint);
    }
    return row;
  }

  /** A line of the figure's own (a note about its link) above the key hint. */
  placeLine(line: HTMLElement): void {
    this.body.insertBefore(line, this.hint);
  }

  remove(): void {
    this.body.remove();
  }
}

/** Shows an error in a figure that has no demo (unknown name, module failed to load). */
export function showFigureError(figure: HTMLElement, text: string): void {
  const box = div('demo-body');
  const message = div('demo-message demo-error');
  message.append(paragraph(text));
  box.append(message);
  figure.insertBefore(box, figure.querySelector('figcaption'));
  removePlaceholder(figure);
  figure.dataset.error = text;
}

/** A button of the figure's, in the book's style. */
export function button(label: string, onClick: () => void): HTMLButtonElement {
  const b = document.createElement('button');
  b.type = 'button';
  b.className = 'demo-button';
  b.textContent = label;
  b.addEventListener('click', onClick);
  return b;
}

/** The place the page kept for the picture until the demo mounted. */
function removePlaceholder(figure: HTMLElement): void {
  figure.querySelector(':scope > .demo-placeholder')?.remove();
}

/** The caption as a reader sees it: formulas (MathML) by their glyphs. */
function captionText(figure: HTMLElement): string | undefined {
  const caption = figure.querySelector('figcaption');
  return caption?.textContent?.trim().replace(/\s+/g, ' ') || undefined;
}

function div(className: string): HTMLDivElement {
  const d = document.createElement('div');
  d.className = className;
  return d;
}

function paragraph(text: string): HTMLParagraphElement {
  const p = document.createElement('p');
  p.textContent = text;
  return p;
}
