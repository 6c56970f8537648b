// The state a figure starts in as its link carries it (link key -> link text: every control, point
// field and state of its own), for checking that a figure exercise's answers start where the
// figure starts. The demo is mounted in happy-dom: without WebGL it shows its message, its
// controls are there all the same. Files that use it run in happy-dom (`@vitest-environment`).
import { type DemoModule, figureState } from '../../../src/gl';

const modules = import.meta.glob<DemoModule>('../../../src/chapters/*/*.demo.ts');

/** The initial link state of demo 'ch5/erde'. */
export async function initialState(demo: string): Promise<Record<string, string>> {
  const load = modules[`../../../src/chapters/${demo}.demo.ts`];
  if (!load) throw new Error(`no demo module ${demo}`);
  const figure = document.createElement('figure');
  figure.id = `fig-${demo.split('/')[1]}`;
  figure.append(document.createElement('figcaption'));
  document.body.append(figure);
  const dispose = (await load()).mount(figure);
  try {
    return Object.fromEntries(figureState(figure) ?? []);
  } finally {
    dispose();
    figure.remove();
  }
}
