// The shared context is created without antialiasing. Still frames are drawn into this
// multisampled framebuffer and resolved into the drawing buffer, so they look as an
// antialiased context draws them; frames of a figure in motion go straight into the drawing
// buffer: SwiftShader spends most of an animation frame on four samples per pixel and their
// resolve.

/** Samples per pixel of still frames: what Chromium, Firefox and WebKit give an antialiased context. */
const SAMPLES = 4;

export class Multisample {
  private readonly fbo: WebGLFramebuffer;
  private readonly color: WebGLRenderbuffer;
  private readonly depth: WebGLRenderbuffer;
  private readonly samples: number;
  private readonly format: GLenum;
  private width = 0;
  private height = 0;
  /**
   * A multisampled blit needs the formats of both framebuffers to be identical (Chromium: RGB8
   * for a context without alpha); where the drawing buffer's differs (a trial blit tells),
   * frames are resolved into this texture first and copied on from there.
   */
  private via: { fbo: WebGLFramebuffer; texture: WebGLTexture; width: number; height: number } | null = null;
  private readonly direct: boolean;

  /** null when the context offers no multisampling for renderbuffers. */
  static create(gl: WebGL2RenderingContext): Multisample | null {
    const format = gl.getContextAttributes()?.alpha ? gl.RGBA8 : gl.RGB8;
    const max = gl.getInternalformatParameter(gl.RENDERBUFFER, format, gl.SAMPLES) as Int32Array | null;
    const samples = Math.min(SAMPLES, max?.[0] ?? 0);
    return samples > 1 ? new Multisample(gl, samples, format) : null;
  }

  private constructor(gl: WebGL2RenderingContext, samples: number, format: GLenum) {
    this.samples = samples;
    this.format = format;
    this.fbo = gl.createFramebuffer();
    this.color = gl.createRenderbuffer();
    this.depth = gl.createRenderbuffer();
    // Asked once, before any demo drew on this context: an error of a demo's is not taken for ours.
    this.grow(gl, 1, 1);
    gl.bindFramebuffer(gl.READ_FRAMEBUFFER, this.fbo);
    gl.bindFramebuffer(gl.DRAW_FRAMEBUFFER, null);
    gl.blitFramebuffer(0, 0, 1, 1, 0, 0, 1, 1, gl.COLOR_BUFFER_BIT, gl.NEAREST);
    this.direct = gl.getError() === gl.NO_ERROR;
    gl.bindFramebuffer(gl.FRAMEBUFFER, null);
  }

  /** Makes the buffer at least width x height (each growth reallocates it: the host asks once for the largest demo). */
  grow(gl: WebGL2RenderingContext, width: number, height: number): void {
    if (width <= this.width && height <= this.height) return;
    this.width = Math.max(this.width, width);
    this.height = Math.max(this.height, height);
    gl.bindRenderbuffer(gl.RENDERBUFFER, this.color);
    gl.renderbufferStorageMultisample(gl.RENDERBUFFER, this.samples, this.format, this.width, this.height);
    gl.bindRenderbuffer(gl.RENDERBUFFER, this.depth);
    gl.renderbufferStorageMultisample(gl.RENDERBUFFER, this.samples, gl.DEPTH_COMPONENT24, this.width, this.height);
    gl.bindRenderbuffer(gl.RENDERBUFFER, null);
    gl.bindFramebuffer(gl.FRAMEBUFFER, this.fbo);
    gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.RENDERBUFFER, this.color);
    gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.DEPTH_ATTACHMENT, gl.RENDERBUFFER, this.depth);
    gl.bindFramebuffer(gl.FRAMEBUFFER, null);
  }

  /**
   * Grows the buffer and has its storage allocated now, by clearing it (drivers allocate on
   * first use): ahead of the frame that needs it.
   */
  prepare(gl: WebGL2RenderingContext, width: number, height: number): void {
    this.grow(gl, width, height);
    gl.bindFramebuffer(gl.FRAMEBUFFER, this.fbo);
    gl.disable(gl.SCISSOR_TEST);
    gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
    gl.bindFramebuffer(gl.FRAMEBUFFER, null);
  }

  /** The frame about to be drawn goes into the multisampled buffer. */
  bind(gl: WebGL2RenderingContext): void {
    gl.bindFramebuffer(gl.FRAMEBUFFER, this.fbo);
  }

  /** Resolves the lower left width x height pixels into the drawing buffer. */
  resolve(gl: WebGL2RenderingContext, width: number, height: number): void {
    this.blit(gl, width, height);
    // Without it Chromium 156 + SwiftShader now and then took the first resolved frame of a new
    // context away (transferToImageBitmap) before the blit had landed: a black picture, on a
    // busy machine in 24 of 60 fresh page loads, with the flush in none of 60.
    gl.flush();
  }

  private blit(gl: WebGL2RenderingContext, width: number, height: number): void {
    gl.disable(gl.SCISSOR_TEST);
    gl.disable(gl.RASTERIZER_DISCARD);
    gl.bindFramebuffer(gl.READ_FRAMEBUFFER, this.fbo);
    if (this.direct) {
      gl.bindFramebuffer(gl.DRAW_FRAMEBUFFER, null);
      gl.blitFramebuffer(0, 0, width, height, 0, 0, width, height, gl.COLOR_BUFFER_BIT, gl.NEAREST);
      gl.bindFramebuffer(gl.FRAMEBUFFER, null);
      return;
    }
    const via = this.resolveTarget(gl);
    gl.bindFramebuffer(gl.READ_FRAMEBUFFER, this.fbo);
    gl.bindFramebuffer(gl.DRAW_FRAMEBUFFER, via.fbo);
    gl.blitFramebuffer(0, 0, width, height, 0, 0, width, height, gl.COLOR_BUFFER_BIT, gl.NEAREST);
    gl.bindFramebuffer(gl.READ_FRAMEBUFFER, via.fbo);
    gl.bindFramebuffer(gl.DRAW_FRAMEBUFFER, null);
    gl.blitFramebuffer(0, 0, width, height, 0, 0, width, height, gl.COLOR_BUFFER_BIT, gl.NEAREST);
    gl.bindFramebuffer(gl.FRAMEBUFFER, null);
  }

  private resolveTarget(gl: WebGL2RenderingContext): { fbo: WebGLFramebuffer; texture: WebGLTexture } {
    if (!this.via || this.via.width < this.width || this.via.height < this.height) {
      if (this.via) {
        gl.deleteFramebuffer(this.via.fbo);
        gl.deleteTexture(this.via.texture);
      }
      const texture = gl.createTexture();
      gl.bindTexture(gl.TEXTURE_2D, texture);
      gl.texStorage2D(gl.TEXTURE_2D, 1, this.format, this.width, this.height);
      gl.bindTexture(gl.TEXTURE_2D, null);
      const fbo = gl.createFramebuffer();
      gl.bindFramebuffer(gl.FRAMEBUFFER, fbo);
      gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, texture, 0);
      this.via = { fbo, texture, width: this.width, height: this.height };
    }
    return this.via;
  }
}
