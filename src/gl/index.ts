// Placeholder until the GL runtime issue lands.
export type Dispose = () => void;
export interface DemoModule {
  mount(figure: HTMLElement): Dispose;
}
export function mountFigures(_root: ParentNode, _loaders: Record<string, () => Promise<DemoModule>>): void {}
