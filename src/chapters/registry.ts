// Every demo is a file src/chapters/<chapter>/<name>.demo.ts exporting `mount(figure)`.
// Its name is '<chapter>/<name>', e.g. 'ch1/rotating-triangle'; figures refer to it by data-demo.
// Every chapter's exercises are src/chapters/<chapter>/exercises.ts, exporting `exercises`
// (name -> Exercise, src/gl/exercise.ts); the text places one by data-exercise="ch3/diagonal-inverse".
// The loaders are lazy, so a page only downloads the demos and exercises it shows. (One module for
// both: the chunk that loads them is the runtime's own, so no engine is asked to preload it again.)
import type { DemoModule, ExerciseModule } from '../gl';

const modules = import.meta.glob<DemoModule>('./*/*.demo.ts');

export const demoLoaders: Record<string, () => Promise<DemoModule>> = Object.fromEntries(
  Object.entries(modules).map(([path, load]) => [path.replace(/^\.\//, '').replace(/\.demo\.ts$/, ''), load]),
);

const exerciseModules = import.meta.glob<ExerciseModule>('./*/exercises.ts');

/** By chapter: 'ch3' -> its exercises module. */
export const exerciseLoaders: Record<string, () => Promise<ExerciseModule>> = Object.fromEntries(
  Object.entries(exerciseModules).map(([path, load]) => [path.replace(/^\.\//, '').replace(/\/exercises\.ts$/, ''), load]),
);
