// Types of the `lodkit` package (wasm/js/index.mjs, worker-client.mjs).

export type Metric = 'hoppe99' | 'gh98' | 'gh97';
export type AttributeKind = 'normal' | 'color' | 'texcoord' | 'tangent' | 'weight' | 'generic';

/** One channel group of a vertex's attribute vector; groups are packed in order, `width` floats each (1..16). */
export interface AttributeGroup {
  kind: AttributeKind;
  width: number;
}

/** α per attribute kind (applied to every group of that kind), or one α per group of attributeLayout. */
export type AttributeWeights = Partial<Record<AttributeKind, number>> | number[];

/**
 * Failure of any call. `code` is the core's status name ('InvalidArgument', 'SizeMismatch',
 * 'IndexOutOfRange', 'NonFinite', 'TooManyAttributes', 'Cancelled', 'EmptyMesh') or one of
 * 'OutOfMemory', 'Aborted' (the module died and is being reloaded; await `ready`), 'NotReady',
 * 'Unsupported'. A cancelled call's error has name 'AbortError'.
 */
export class LodkitError extends Error {
  readonly code: string;
}

// The docs of the options the C layer reads are its option table's (pipeline/src/option_table.cpp),
// word for word with "Default …."; wasm/test/option_table.test.mjs fails when they drift apart.
export interface SimplifyOptions {
  /** Target face count as a fraction of the input's (0..1). Used when targetFaces is 0 or absent. Default 0. */
  ratio?: number;
  /** Target face count; 0 = as far as maxError and the validity checks allow. Default 0. */
  targetFaces?: number;
  /** Largest collapse error allowed, relative to the largest bounding-box extent. Default unbounded. */
  maxError?: number;
  /** The quadric: 'hoppe99' (the paper's), 'gh98' or 'gh97' (Garland-Heckbert). Default 'hoppe99'. */
  metric?: Metric;
  /** Quadrics from the mesh simplified so far (paper 6.1). Default true. */
  memoryless?: boolean;
  /** Keep the enclosed volume (paper 6.2). Default true. */
  preserveVolume?: boolean;
  /** Vertices on open boundaries never move. Default false. */
  lockBorder?: boolean;
  /** Straight open borders keep their line and corners (curved ones follow the boundary quadric). Default true. */
  keepStraightBorders?: boolean;
  /** With placement 'endpoints': after the last collapse a vertex may move to an input vertex merged into it
   *  that fits the input better. Default true. */
  refineEndpoints?: boolean;
  /** A run (each level of a chain) left more than 5 % above its face target is finished by vertex clustering
   *  (placement 'optimal' only; the report's `clustered` says when). Default false. */
  allowSloppy?: boolean;
  /** After the last collapse, re-solve every vertex's attributes by least squares against the input
   *  (lodkit/attribute_fit.h; placement 'optimal' only; skin weights are kept): 0-21 % lower attribute error
   *  (bunny normals 5-8 %), about a third more time on a chain. The report's `attributesFitted` says when.
   *  Default false. */
  attributeFit?: boolean;
  /** 'optimal': positions and attributes solved; 'endpoints': output vertices are input vertices. Default 'optimal'. */
  placement?: 'optimal' | 'endpoints';
  /** Layout of the attributes array; absent or [] = no attributes. */
  attributeLayout?: AttributeGroup[];
  /** Attribute weights α (defaults: the core's defaultAttributeWeight per kind). */
  weights?: AttributeWeights;
  /** The given weights are meshoptimizer's (simplifyWithAttributes), not α: scaled so attributes weigh against
   *  positions as there (SimplifyOptions.meshoptWeights); LodkitSimplifier sets it. Default false. */
  meshoptWeights?: boolean;
  /** Per-vertex lock flags (1 = never moves), one per vertex. */
  vertexLock?: Uint8Array;
  /** Weld positions closer than this (input units) into one vertex. Default 0: bitwise-equal only. */
  weldEpsilon?: number;
  /** Weight of the edge quadrics on open boundaries. Default 1. */
  boundaryWeight?: number;
  /** Weight of the edge quadrics on attribute discontinuities (creases, seams). Default 1. */
  sharpEdgeWeight?: number;
  /** Veto a collapse that turns a surviving face's normal by more than this many degrees. Default 60. */
  maxNormalRotationDeg?: number;
  /** Allow collapses that delete the last faces around a vertex. Default false. */
  allowComponentRemoval?: boolean;
  /** Endpoints placement: let a vertex collapse across its attribute seams onto another's wedges even when
   *  an attribute is outside the cost (meshoptimizer's 'Permissive'). Default false. */
  permissive?: boolean;
  /** Corners of different input vertices never share a wedge (kept apart even when equal). Default false. */
  keepInputVertices?: boolean;
  /** Called now and then with the fraction done; return false to stop (the call then throws Cancelled). */
  onProgress?: (fraction: number) => boolean | void;
}

export interface SimplifyReport {
  /** α per attribute group, as used (after meshoptWeights' scaling). */
  attributeWeights: number[];
  build: { inputVertices: number; vertices: number; wedges: number; faces: number; degenerateFaces: number };
  /** Why simplification stopped. */
  stopReason: StopReason;
  /** Why it stopped more than 5 % above its target, in one sentence; '' when it did not. */
  stopNote: string;
  initialFaces: number;
  /** The face target the options gave (0: none, an error bound or vetoes stop). */
  targetFaces: number;
  finalFaces: number;
  collapses: number;
  /** Error of the last collapse (relative). */
  finalError: number;
  /** Largest error of any collapse (relative). */
  maxError: number;
  /** The mesh's largest bounding-box extent: relative × scale = input units. */
  scale: number;
  /** Placement 'endpoints': vertices the endpoint refinement moved. */
  refinedVertices: number;
  /** Vertices added splitting non-manifold vertices into fans (each fan's copy kept in place). */
  splitVertices: number;
  /** allowSloppy: vertex clustering finished the run (stopReason says why collapsing stopped). */
  clustered: boolean;
  /** attributeFit: the attributes were re-solved against the input. */
  attributesFitted: boolean;
  rejected: Rejections;
}

export type StopReason = 'targetReached' | 'errorBound' | 'noValidCollapse' | 'topologyLimit' | 'cancelled';
/** Collapses refused, by veto (a candidate counts each time it reached the front and was refused). */
export type Rejections = Record<'linkCondition' | 'foldOver' | 'degenerateFace' | 'tetrahedron' | 'componentRemoval' | 'locked' | 'nonManifold' | 'seam' | 'highValence' | 'nonFinite', number>;

export interface SimplifyResult {
  /** 3 per face, into the output vertices. */
  indices: Uint32Array;
  /** 3 per output vertex. */
  positions: Float32Array;
  /** m per output vertex in attributeLayout order; null when there is no layout. */
  attributes: Float32Array | null;
  /** Largest collapse error, relative to the largest bounding-box extent (report.scale). */
  error: number;
  /** Per output vertex, the (lowest) input vertex it came from. */
  sourceVertex: Uint32Array;
  report: SimplifyReport;
}

export interface MeshArrays {
  indices: Uint32Array;
  positions: Float32Array;
  attributes?: Float32Array | null;
  attributeLayout?: AttributeGroup[];
}

export interface MeasureOptions {
  /** Points sampled on each mesh. Default 1,000,000. */
  samples?: number;
  /** Default 1; equal seeds give equal samples. */
  seed?: number;
}

export interface OneSidedDistance {
  samples: number;
  rms: number;
  max: number;
}

export interface AttributeDeviation {
  kind: AttributeKind;
  width: number;
  rms: number;
  max: number;
  /** Normal and tangent groups only. */
  meanAngleDeg?: number;
  maxAngleDeg?: number;
}

export interface MeasureResult {
  /** Both directions combined, input units. */
  geometricRms: number;
  geometricMax: number;
  /** The same divided by `diagonal`. */
  relativeRms: number;
  relativeMax: number;
  hausdorff: number;
  /** Bounding-box diagonal of the original. */
  diagonal: number;
  originalToSimplified: OneSidedDistance;
  simplifiedToOriginal: OneSidedDistance;
  attributes: AttributeDeviation[];
}

export interface GenerateLodsOptions {
  /** Face-count ratios per level, descending; 1 = the original. Default [1, 0.5, 0.25, 0.125, 0.0625]. */
  levels?: number[];
  /** Error bounds per level after the original, ascending (relative to the mesh's extent); overrides levels.
   *  Default none. */
  errors?: number[];
  /** How levels are written: MSFT_lod nodes, plain extra nodes, or index-only levels over one vertex buffer
   *  ('shared-vertices' means placement 'endpoints' unless a placement is given). Default 'msft_lod'. */
  layout?: 'msft_lod' | 'nodes' | 'shared-vertices';
  /** The quadric: 'hoppe99' (the paper's), 'gh98' or 'gh97' (Garland-Heckbert). Default 'hoppe99'. */
  metric?: Metric;
  /** Quadrics from the mesh simplified so far (paper 6.1). Default true. */
  memoryless?: boolean;
  /** Keep the enclosed volume (paper 6.2). Default true. */
  preserveVolume?: boolean;
  /** Vertices on open boundaries never move. Default false. */
  lockBorder?: boolean;
  /** Straight open borders keep their line and corners (curved ones follow the boundary quadric). Default true. */
  keepStraightBorders?: boolean;
  /** 'optimal': positions and attributes solved; 'endpoints': output vertices are input vertices. Default 'optimal'. */
  placement?: 'optimal' | 'endpoints';
  /** With placement 'endpoints': after the last collapse a vertex may move to an input vertex merged into it
   *  that fits the input better. Default true. */
  refineEndpoints?: boolean;
  /** A run (each level of a chain) left more than 5 % above its face target is finished by vertex clustering
   *  (placement 'optimal' only; the report's `clustered` says when). Default false. */
  allowSloppy?: boolean;
  /** After the last collapse, re-solve every vertex's attributes by least squares against the input
   *  (lodkit/attribute_fit.h; placement 'optimal' only; skin weights are kept): 0-21 % lower attribute error
   *  (bunny normals 5-8 %), about a third more time on a chain. The report's `attributesFitted` says when.
   *  Default false. */
  attributeFit?: boolean;
  /** Attribute weights α by kind: normal, color, texcoord (uv on the command line), tangent, weight, morph
   *  (morph targets and custom streams). Default the core's defaultAttributeWeight per kind. */
  weights?: Partial<Record<'normal' | 'color' | 'texcoord' | 'tangent' | 'weight' | 'morph', number>>;
  /** Also optimize each level for overdraw (meshopt_optimizeOverdraw). Default false. */
  optimizeOverdraw?: boolean;
  /** Error-measure samples per level and direction; 0 = one per 8 faces, 4,000..25,000, plus as many
   *  vertex probes at most for the max (the report's rmsUncertainty is the rms's relative standard error).
   *  Default 0. */
  measureSamples?: number;
  /** A level serves while its measured error spans at most this many pixels (sets the MSFT_screencoverage
   *  thresholds). Default 1. */
  pixelTolerance?: number;
  /** The height in pixels of the screen pixelTolerance is for. Default 1080. */
  screenHeightPixels?: number;
  /** Side files of a .gltf (buffers, images), by URI. */
  resources?: Record<string, Uint8Array>;
  /** Name of the input for messages and format detection. Default 'input.glb'. */
  name?: string;
  onProgress?: (fraction: number) => boolean | void;
}

/** One level of one mesh's chain (the pipeline's LevelReport; the CLI's --json has the same keys). */
export interface LevelReport {
  level: number;
  triangles: number;
  vertices: number;
  targetRatio: number;
  errorBound: number;
  simplifierError: number;
  rmsError: number;
  maxError: number;
  relativeRmsError: number;
  rmsUncertainty: number;
  acmrBefore: number;
  acmrAfter: number;
  seconds: number;
  /** Of `seconds`: the core's simplification, and the attribute fit (0 when it did not run). */
  simplifySeconds: number;
  attributesFitted: boolean;
  fitSeconds: number;
  screenCoverage: number;
  /** The triangle target the level was given (0 for level 0 and error-bound levels). */
  targetTriangles: number;
  stopReason: StopReason;
  /** Why the level stopped more than 5 % above its target; '' when it did not. */
  stopNote: string;
  rejected: Rejections;
  /** allowSloppy: vertex clustering finished the level. */
  clustered: boolean;
}

export interface GenerateLodsReport {
  meshes: { mesh: number; name: string; boundingRadius: number; diagonal: number; levels: LevelReport[] }[];
  /** The input's warnings, then one per level that missed its target ("mesh 0 'hull' level 3: stopped at …"). */
  warnings: string[];
}

export interface GenerateLodsResult {
  glb: Uint8Array;
  report: GenerateLodsReport;
}

/** Resolves when the module is loaded; replaced by a new promise while it reloads after an abort. */
export let ready: Promise<void>;
/** Loads or reloads the module; maximumMemory caps its heap (bytes, 16 MB..2 GB). */
export function init(options?: { maximumMemory?: number }): Promise<void>;

export function simplify(
  indices: Uint32Array,
  positions: Float32Array,
  attributes: Float32Array | null,
  options?: SimplifyOptions,
): SimplifyResult;

export function measure(a: MeshArrays, b: MeshArrays, options?: MeasureOptions): MeasureResult;

/** Whether this build of the module has the glTF pipeline (generateLods); call after `ready`. */
export function hasPipeline(): boolean;

export function generateLods(bytes: Uint8Array, options?: GenerateLodsOptions): GenerateLodsResult;

export type SimplifierFlags =
  | 'LockBorder' | 'Sparse' | 'ErrorAbsolute' | 'Prune' | 'Regularize' | 'Permissive' | 'RegularizeLight'
  | 'PreserveFolds' | 'ErrorClamped';

/**
 * Shaped like meshoptimizer's MeshoptSimplifier: output indices refer to the input vertices, strides in
 * floats, errors relative to the mesh extent unless 'ErrorAbsolute'. 'LockBorder', 'Prune',
 * 'ErrorAbsolute' and 'Permissive' have meshoptimizer's meaning; the other flags are accepted and have no
 * effect.
 * attribute_weights are in meshoptimizer's units (SimplifyOptions.meshoptWeights).
 */
export const LodkitSimplifier: {
  supported: boolean;
  readonly ready: Promise<void>;
  useExperimentalFeatures: boolean;
  compactMesh: (indices: Uint32Array) => [Uint32Array, number];
  getScale: (vertex_positions: Float32Array, vertex_positions_stride: number) => number;
  simplify: (
    indices: Uint32Array,
    vertex_positions: Float32Array,
    vertex_positions_stride: number,
    target_index_count: number,
    target_error: number,
    flags?: SimplifierFlags[],
  ) => [Uint32Array, number];
  simplifyWithAttributes: (
    indices: Uint32Array,
    vertex_positions: Float32Array,
    vertex_positions_stride: number,
    vertex_attributes: Float32Array,
    vertex_attributes_stride: number,
    attribute_weights: number[],
    vertex_lock: Uint8Array | null,
    target_index_count: number,
    target_error: number,
    flags?: SimplifierFlags[],
  ) => [Uint32Array, number];
  /** Always throws a LodkitError with code 'Unsupported': LODkit simplifies triangle meshes only. */
  simplifyPoints: (...args: unknown[]) => never;
};

export interface CallOptions {
  onProgress?: (fraction: number) => void;
  signal?: AbortSignal;
  /** Move the input arrays' buffers to the worker instead of copying them. Default false. */
  transfer?: boolean;
}

/** The same calls in a worker (browser module Worker or node worker_threads), as promises. */
export class LodkitWorker {
  constructor(options?: { maximumMemory?: number; url?: string | URL });
  readonly ready: Promise<void>;
  simplify(
    indices: Uint32Array,
    positions: Float32Array,
    attributes: Float32Array | null,
    options?: Omit<SimplifyOptions, 'onProgress'>,
    call?: CallOptions,
  ): Promise<SimplifyResult>;
  measure(a: MeshArrays, b: MeshArrays, options?: MeasureOptions, call?: CallOptions): Promise<MeasureResult>;
  generateLods(bytes: Uint8Array, options?: Omit<GenerateLodsOptions, 'onProgress'>, call?: CallOptions): Promise<GenerateLodsResult>;
  terminate(): void;
}
