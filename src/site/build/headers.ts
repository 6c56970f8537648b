// The figures' headers as the build reads them: each demo module is loaded as a module (Vite's
// module runner, in Node) and its exported `header` (src/gl/figure.ts) checked as the page's
// runtime reads it. The aspect gives the picture's place, kept free before the demo mounts, so
// the text below does not jump when it does (chapter.ts).
import { existsSync, readdirSync } from 'node:fs';
import { resolve } from 'node:path';
import { createServer, createServerModuleRunner } from 'vite';
import { headerProblem } from '../../gl/figure.ts';
import { SiteBuildError } from './html.ts';

/** Demo name ('ch1/my-first-3d') -> width / height of its picture. */
export type DemoAspects = ReadonlyMap<string, number>;

/** Loads a module by its path from the root ('/src/chapters/ch1/x.demo.ts') and gives its exports. */
export type ImportModule = (path: string) => Promise<Record<string, unknown>>;

export interface HeaderOptions {
  /** How modules are loaded; default: a module runner of its own, closed afterwards. In dev: the dev server's. */
  readonly importModule?: ImportModule;
  /** A module that does not load or has no valid header: by default the build fails; in dev it is reported here and left out. */
  readonly onError?: (error: SiteBuildError) => void;
}

/** Every demo module of the book, as paths from the root: 'src/chapters/ch1/my-first-3d.demo.ts'. */
export function demoModules(root: string): string[] {
  const chapters = resolve(root, 'src/chapters');
  if (!existsSync(chapters)) return [];
  return readdirSync(chapters, { withFileTypes: true })
    .filter((d) => d.isDirectory())
    .flatMap((d) => readdirSync(resolve(chapters, d.name)).filter((f) => f.endsWith('.demo.ts')).map((f) => `src/chapters/${d.name}/${f}`))
    .sort();
}

/**
 * The aspect of every demo module's header.
 * @throws SiteBuildError naming the file of a module that does not load or exports no valid header (unless `onError`)
 */
export async function loadDemoAspects(root: string, options: HeaderOptions = {}): Promise<Map<string, number>> {
  if (options.importModule) return readHeaders(root, options.importModule, options.onError);
  const server = await createServer({
    configFile: false,
    root,
    server: { middlewareMode: true, hmr: false, ws: false, watch: null },
    appType: 'custom',
    logLevel: 'error',
  });
  const runner = createServerModuleRunner(server.environments.ssr, { hmr: false });
  try {
    return await readHeaders(root, (path) => runner.import(path), options.onError);
  } finally {
    await runner.close();
    await server.close();
  }
}

async function readHeaders(root: string, importModule: ImportModule, onError?: (error: SiteBuildError) => void): Promise<Map<string, number>> {
  const aspects = new Map<string, number>();
  for (const file of demoModules(root)) {
    try {
      aspects.set(file.replace(/^src\/chapters\//, '').replace(/\.demo\.ts$/, ''), await headerAspect(file, importModule));
    } catch (error) {
      const failure = error instanceof SiteBuildError ? error : new SiteBuildError(file, undefined, `the module does not load: ${messageOf(error)}`);
      if (!onError) throw failure;
      onError(failure);
    }
  }
  return aspects;
}

async function headerAspect(file: string, importModule: ImportModule): Promise<number> {
  const module = await importModule(`/${file}`);
  if (!('header' in module)) {
    throw new SiteBuildError(file, undefined, 'exports no header: export const header = figureHeader({ aspect, shaders }) (src/gl/figure.ts)');
  }
  const problem = headerProblem(module.header);
  if (problem) throw new SiteBuildError(file, undefined, `its header is not valid: ${problem}`);
  return (module.header as { aspect: number }).aspect;
}

function messageOf(error: unknown): string {
  return error instanceof Error ? error.message : String(error);
}
