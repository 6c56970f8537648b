// The GL runtime: everything a demo module imports. Contract and example: README.md.
import { installDebugHook } from './debug';

export { Demo, type DemoOptions, NO_WEBGL_MESSAGE } from './demo';
export { type DemoModule, type Dispose, type FigureHeader, figureHeader, headerProblem } from './figure';
export { mountFigures } from './mount';
export { type ExerciseModule, mountExercises } from './exercise-view';
export * from './exercise';
export { figureState } from './demo';
export type { Frame, GLEventListener } from './host';
export { resetState } from './host';
export { ATTRIB, MyShaders, PHONG_SHADERS, ShaderError, type ShaderPair, initShaders } from './shaders';
export { VertexArray } from './vertex-array';
export { Transform } from './transform';
export { Texture, checkerboard, loadTextureImage, type MagFilter, type MinFilter, type Pixels, type TextureOptions, type TextureSource, type Wrap } from './texture';
export { Choice, type Control, Slider, Toggle } from './controls';
export { PointFields, type PointFieldOptions } from './point-fields';
export { MatrixReadout, TextReadout, type MatrixLike } from './readouts';
export { formatNumber, formatQuaternion, formatShort, formatVector, parseNumber } from './format';
export { whenIdle } from './idle';
export { beforeSnapshotEvent } from './print';
export { prefersReducedMotion, recordPageErrors, testMode } from './testmode';
export * from './meshes';
export * from './shapes';
export * from './views';
export * from './plane';
export { MatrixEditor, type MatrixEditorOptions, MatrixView, note, slot, type Matrix } from './matrix-panel';
export { bandTriangles, dashSegments, discTriangles, drawDashedLine, drawDisc, drawFlatArrow, drawRing, drawThickLine, flatArrowParts, type ScreenFacing, screenFacing } from './lines';
export { Labels, type LabelOptions } from './labels';
export { type DragOrbitOptions, wrapDegrees } from './orbit-drag';
export { type OrbitOptions, type OrbitSliders, orbitSliders } from './orbit';
export { PointerHandles, canvasPoint, canvasPointOf, insideNdc, ndcAt, projectToNdc, unproject, viewPointAt, type ClientPoint, type HandleOptions, type PointerHandlesOptions, type View, type ViewportRect } from './pointer';

installDebugHook();
