/**
 * Pixels of the retina panels (thesis Figs. 4.8–4.10, 5.22), kept free of the DOM so they
 * can be unit-tested: where each photoreceptor's dot goes, how big it is, and the 40 × 90
 * retino-cortical map as RGBA bytes.
 *
 * Orientation of the retina image. A photoreceptor at retinal position d = (x, y) (x = the
 * eye's left, y = up, normalised so |d| = 1 at the edge of the field of view) looks through
 * the pinhole toward −(x, y): the optical image on the retina is inverted. The panel shows it
 * upright, as the eye sees the world — the human's left on the panel's left, up at the top:
 * the dot of d goes to canvas (cx + x·R, cy + y·R) with canvas y pointing down.
 */

/** Dots of one retina on a square of `size` px: centres and radii (px), one per photoreceptor. */
export interface RetinaDots {
  x: Float32Array;
  y: Float32Array;
  radius: Float32Array;
  /** Drawing order (outermost first), so the dense fovea is painted last, on top. */
  order: Uint32Array;
}

/** Smallest dot radius (px): foveal photoreceptors are far denser than pixels. */
export const MIN_DOT_RADIUS = 0.6;
/**
 * Dot radius per unit of eccentricity (× R px): 1.2 half-diagonals of the local cell of the
 * log-polar grid, 1.2·√(Δr² + Δt²)/2 with Δr = u(1 − e^(−1/6)) and Δt = u·4° (layout.rs),
 * so that the jittered dots overlap a little and tile the disc.
 */
export const DOT_RADIUS_PER_ECCENTRICITY = 0.6 * Math.hypot(1 - Math.exp(-1 / 6), (4 * Math.PI) / 180);

/** Place the photoreceptors of `layout` (2 per photoreceptor, normalised) on a `size` px square. */
export function retinaDots(layout: ArrayLike<number>, size: number): RetinaDots {
  const n = Math.floor(layout.length / 2);
  const centre = size / 2;
  const scale = size / 2 - 1; // leave the rim pixel for the outline
  const dots: RetinaDots = {
    x: new Float32Array(n),
    y: new Float32Array(n),
    radius: new Float32Array(n),
    order: new Uint32Array(n),
  };
  const eccentricity = new Float32Array(n);
  for (let k = 0; k < n; k++) {
    const x = layout[2 * k];
    const y = layout[2 * k + 1];
    eccentricity[k] = Math.hypot(x, y);
    dots.x[k] = centre + x * scale;
    dots.y[k] = centre + y * scale;
    dots.radius[k] = Math.max(MIN_DOT_RADIUS, DOT_RADIUS_PER_ECCENTRICITY * eccentricity[k] * scale);
  }
  dots.order.set(Array.from({ length: n }, (_, k) => k).sort((a, b) => eccentricity[b] - eccentricity[a]));
  return dots;
}

/** A response in [0, 1] (clamped; NaN → 0) as a byte 0…255. */
export function toByte(value: number): number {
  return value > 0 ? Math.round(Math.min(value, 1) * 255) : 0;
}

/** CSS colour of photoreceptor k of an ONV (RGB interleaved). */
export function onvColor(onv: ArrayLike<number>, k: number): string {
  return `rgb(${toByte(onv[3 * k])} ${toByte(onv[3 * k + 1])} ${toByte(onv[3 * k + 2])})`;
}

/**
 * The retino-cortical map as RGBA bytes: `rings` rows (ring 0, the fovea, at the top) ×
 * `angles` columns (angle 0 at the left), pixel (i, j) = photoreceptor k = i·angles + j.
 */
export function corticalImage(
  onv: ArrayLike<number>,
  rings: number,
  angles: number,
  out = new Uint8ClampedArray(4 * rings * angles),
): Uint8ClampedArray {
  const n = rings * angles;
  if (onv.length < 3 * n) throw new RangeError(`corticalImage: the ONV has ${onv.length} values, expected ${3 * n}`);
  for (let k = 0; k < n; k++) {
    out[4 * k] = toByte(onv[3 * k]);
    out[4 * k + 1] = toByte(onv[3 * k + 1]);
    out[4 * k + 2] = toByte(onv[3 * k + 2]);
    out[4 * k + 3] = 255;
  }
  return out;
}

/** Paint the retina: a dark disc for the field of view, then one filled dot per photoreceptor inside it. */
export function drawRetina(context: CanvasRenderingContext2D, dots: RetinaDots, onv: ArrayLike<number>, size: number): void {
  context.save();
  context.fillStyle = '#14171c';
  context.beginPath();
  context.arc(size / 2, size / 2, size / 2 - 0.5, 0, 2 * Math.PI);
  context.fill();
  context.clip(); // the outer dots stop at the edge of the field of view
  for (const k of dots.order) {
    context.fillStyle = onvColor(onv, k);
    context.beginPath();
    context.arc(dots.x[k], dots.y[k], dots.radius[k], 0, 2 * Math.PI);
    context.fill();
  }
  context.restore();
}
