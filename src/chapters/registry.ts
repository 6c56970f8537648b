// Every demo is a file src/chapters/<chapter>/<name>.demo.ts exporting `mount(figure)`.
// Its name is '<chapter>/<name>', e.g. 'ch1/rotating-triangle'; figures refer to it by data-demo.
// The loaders are lazy, so a page only downloads the demos it shows.
import type { DemoModule } from '../gl';

const modules = import.meta.glob<DemoModule>('./*/*.demo.ts');

export const demoLoaders: Record<string, () => Promise<DemoModule>> = Object.fromEntries(
  Object.entries(modules).map(([path, load]) => [path.replace(/^\.\//, '').replace(/\.demo\.ts$/, ''), load]),
);
