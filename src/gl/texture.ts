// Textures (notes 8.2): a 2D texture made from pixels (e.g. a generated checkerboard) or from
// a bundled image, with its wrap mode and filters. Texture coordinates (s, t) reach the shader
// as attribute 3 (VertexArray.setTexCoord); the texel colour is read in the fragment shader.
//
// Like every GL object a demo creates, the texture belongs to the demo: the host deletes it
// when the demo is disposed, and after a context loss the demo's init creates it again. So
// create textures in init, from a source that is already in memory: pixels, or an image
// decoded beforehand with loadTextureImage (start the demo once that has resolved).
import { host } from './host';

/** RGBA pixels, 4 bytes per texel, row by row from the BOTTOM row up (t = 0 is the bottom). */
export interface Pixels {
  readonly width: number;
  readonly height: number;
  readonly data: Uint8Array;
}

/** Pixels, or an ImageBitmap whose first row is the BOTTOM of the picture (as loadTextureImage decodes it). */
export type TextureSource = Pixels | ImageBitmap;

export type Wrap = 'REPEAT' | 'MIRRORED_REPEAT' | 'CLAMP_TO_EDGE';
export type MagFilter = 'NEAREST' | 'LINEAR';
export type MinFilter = MagFilter | 'NEAREST_MIPMAP_NEAREST' | 'LINEAR_MIPMAP_NEAREST' | 'NEAREST_MIPMAP_LINEAR' | 'LINEAR_MIPMAP_LINEAR';

export interface TextureOptions {
  /** Wrap mode for s and t (default 'REPEAT', as in OpenGL). */
  wrap?: Wrap;
  /** Default 'LINEAR'. */
  magFilter?: MagFilter;
  /** Default 'LINEAR'; a *_MIPMAP_* filter needs mipmaps. */
  minFilter?: MinFilter;
  /** Build the mipmap levels (default true). */
  mipmaps?: boolean;
}

/** A 2D texture on one texture unit. */
export class Texture {
  readonly texture: WebGLTexture;
  readonly width: number;
  readonly height: number;
  private hasMipmaps = false;

  constructor(gl: WebGL2RenderingContext, source: TextureSource, options: TextureOptions = {}) {
    const { width, height } = source;
    if (!(width > 0 && height > 0)) throw new RangeError(`Texture: empty source (${width} x ${height})`);
    if ('data' in source && source.data.length !== width * height * 4) {
      throw new RangeError(`Texture: ${width} x ${height} texels need ${width * height * 4} bytes, got ${source.data.length}`);
    }
    this.width = width;
    this.height = height;
    this.texture = gl.createTexture();
    gl.bindTexture(gl.TEXTURE_2D, this.texture);
    if ('data' in source) {
      gl.pixelStorei(gl.UNPACK_ALIGNMENT, 1);
      gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA8, width, height, 0, gl.RGBA, gl.UNSIGNED_BYTE, source.data);
    } else {
      // WebGL ignores UNPACK_FLIP_Y_WEBGL for an ImageBitmap: it must come flipped already
      // (loadTextureImage decodes with imageOrientation 'flipY'), so that t = 0 is the bottom edge.
      gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA8, gl.RGBA, gl.UNSIGNED_BYTE, source);
    }
    if (options.mipmaps !== false) {
      gl.generateMipmap(gl.TEXTURE_2D);
      this.hasMipmaps = true;
    }
    gl.bindTexture(gl.TEXTURE_2D, null);
    this.setWrap(gl, options.wrap ?? 'REPEAT');
    this.setFilter(gl, options.minFilter ?? 'LINEAR', options.magFilter ?? 'LINEAR');
  }

  /** How coordinates outside [0, 1] are read, for s and t alike. */
  setWrap(gl: WebGL2RenderingContext, wrap: Wrap): void {
    gl.bindTexture(gl.TEXTURE_2D, this.texture);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_S, gl[wrap]);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_T, gl[wrap]);
    gl.bindTexture(gl.TEXTURE_2D, null);
  }

  /** Filters when a texel covers less (min) or more (mag) than one pixel. */
  setFilter(gl: WebGL2RenderingContext, min: MinFilter, mag: MagFilter): void {
    if (min.includes('MIPMAP') && !this.hasMipmaps) throw new RangeError(`Texture: filter ${min} needs mipmaps`);
    gl.bindTexture(gl.TEXTURE_2D, this.texture);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl[min]);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl[mag]);
    gl.bindTexture(gl.TEXTURE_2D, null);
  }

  /** Binds the texture to texture unit `unit` and points the sampler uniform `name` of `program` at it. */
  bind(gl: WebGL2RenderingContext, program: WebGLProgram, name: string, unit = 0): void {
    gl.activeTexture(gl.TEXTURE0 + unit);
    gl.bindTexture(gl.TEXTURE_2D, this.texture);
    gl.useProgram(program);
    gl.uniform1i(gl.getUniformLocation(program, name), unit);
  }

  /** Deletes the GL texture (the host also does this when the demo is disposed). */
  dispose(gl: WebGL2RenderingContext): void {
    gl.deleteTexture(this.texture);
  }
}

/**
 * A checkerboard of `cells` x `cells` squares, each `texelsPerCell` texels wide, in the colours
 * a and b (RGB, 0..255); the bottom-left square has colour a.
 */
export function checkerboard(cells: number, texelsPerCell: number, a: readonly number[], b: readonly number[]): Pixels {
  if (!Number.isInteger(cells) || cells < 1 || !Number.isInteger(texelsPerCell) || texelsPerCell < 1) {
    throw new RangeError(`checkerboard: cells and texelsPerCell must be positive integers, got ${cells}, ${texelsPerCell}`);
  }
  const n = cells * texelsPerCell;
  const data = new Uint8Array(n * n * 4);
  for (let j = 0; j < n; j++) {
    for (let i = 0; i < n; i++) {
      const c = (Math.floor(i / texelsPerCell) + Math.floor(j / texelsPerCell)) % 2 === 0 ? a : b;
      data.set([c[0] ?? 0, c[1] ?? 0, c[2] ?? 0, 255], (j * n + i) * 4);
    }
  }
  return { width: n, height: n, data };
}

/**
 * Loads and decodes an image for a texture. In test mode the page is not "ready" before the
 * image has arrived (or failed), so screenshots never catch a demo waiting for its picture.
 * @param url - best `new URL('…', import.meta.url)`, so the path works from every page
 */
export function loadTextureImage(url: string | URL): Promise<ImageBitmap> {
  const release = host.hold();
  return fetch(url)
    .then((response) => {
      if (!response.ok) throw new Error(`Texturbild ${String(url)}: HTTP ${response.status}`);
      return response.blob();
    })
    // Image files store the top row first, textures start at t = 0 at the bottom: decode flipped.
    .then((blob) => createImageBitmap(blob, { imageOrientation: 'flipY' }))
    .finally(release);
}
