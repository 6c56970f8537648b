// The demo gallery (demos.html): not part of the reading path, for testing and embedding.
//   demos.html                                  list of every demo
//   demos.html?demo=ch1/rotating-triangle       one demo
//   demos.html?demo=ch1/my-first-2d,ch1/my-first-3d&repeat=10   several, each repeated (stress test)
//   add &test for test mode (see docs/test-mode.md); then window.__mountDemo(name) mounts one more
import './gallery.css';
import { demoLoaders } from './chapters/registry';
import { mountFigures, recordPageErrors, testMode } from './gl';
import { selfTestDemos } from './gl/selftest';
import { initSiteUi } from './site/ui';

recordPageErrors();
initSiteUi();
const loaders = { ...demoLoaders, ...selfTestDemos };
const params = new URLSearchParams(location.search);
const names = params.getAll('demo').flatMap((d) => d.split(',')).map((d) => d.trim()).filter(Boolean);
const repeat = Math.min(100, Math.max(1, Math.floor(Number(params.get('repeat') ?? 1)) || 1));
const main = document.getElementById('gallery')!;

if (names.length === 0) {
  const list = document.createElement('ul');
  list.className = 'gallery-list';
  for (const name of Object.keys(demoLoaders).sort()) {
    const a = document.createElement('a');
    a.href = `?demo=${encodeURIComponent(name)}`;
    a.textContent = name;
    const li = document.createElement('li');
    li.append(a);
    list.append(li);
  }
  main.append(list);
} else {
  for (let i = 0; i < repeat; i++) {
    for (const name of names) {
      const figure = document.createElement('figure');
      figure.className = 'demo';
      figure.dataset.demo = name;
      figure.id = `fig-${name.replace(/\W+/g, '-')}${repeat > 1 ? `-${i + 1}` : ''}`;
      const caption = document.createElement('figcaption');
      caption.textContent = name;
      figure.append(caption);
      main.append(figure);
    }
  }
  document.title = `${names.join(', ')} – Demo-Galerie`;
}
mountFigures(document, loaders);

declare global {
  interface Window {
    /** Test mode only: mounts demo `name` in a new figure at the top of the page; resolves to its dispose. */
    __mountDemo?: (name: string) => Promise<() => void>;
  }
}

if (testMode) {
  window.__mountDemo = async (name) => {
    const load = loaders[name];
    if (!load) throw new Error(`unknown demo ${name}`);
    const figure = document.createElement('figure');
    figure.className = 'demo';
    figure.dataset.demo = name;
    main.prepend(figure);
    const dispose = (await load()).mount(figure);
    return () => {
      dispose();
      figure.remove();
    };
  };
}
