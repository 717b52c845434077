// The retina's raycast on the GPU: one invocation per photoreceptor, the same rays, tests,
// Phong shading, shadow rays, mirror bounces and aperture-integrated ball as the CPU path
// (`retina/onv.rs`, `retina/raycast.rs`, `world/geometry.rs`), in f32.
//
// Buffers are written by `gpu/upload.rs` (sizes and units there). World coordinates are
// relative to the pupil (m), which keeps f32 positions small where the rays start.
//
// f32 choices (see `gpu/gpu_retina.rs` for the error budget): the sphere test uses the stable
// discriminant r² − |oc − (oc·d)d|²; the ball's angle δ is atan2(|d × u|, d·u) in the eye
// frame, not acos(d·u); the covered fraction uses the segment form r²/2·(θ − sin θ) with a
// series for small θ, not the f64 lens formula, whose terms cancel when the aperture is far
// smaller than the ball; sin and cos are polynomials, not the built-ins (2^-11 allowed).

struct Params {
    eye_to_world: mat3x3<f32>, // columns: left, up, gaze (world)
    ball: vec4<f32>,           // unit direction to the ball's centre (eye frame), angular radius (rad)
    key_direction: vec4<f32>,  // unit, toward the key light
    key: vec4<f32>,            // key-light RGB
    ambient: vec4<f32>,        // ambient RGB
    background: vec4<f32>,     // RGB of rays that hit nothing
    counts: vec4<u32>,         // photoreceptors, objects, ball index (NONE: no ball), reflection depth
}

struct Object {
    g0: vec4<f32>,     // sphere (c, r); capsule (a, r); cylinder (cx, y0, cz, r); plane (n, offset)
    g1: vec4<f32>,     // capsule (b, 0); cylinder (y1, 0, 0, 0)
    bounds: vec4<f32>, // bounding sphere (c, r); r < 0: unbounded
    color: vec4<f32>,  // RGB, mirror reflectance
    coeffs: vec4<f32>, // ambient, diffuse, specular, shininess
    info: vec4<u32>,   // kind (0 sphere, 1 capsule, 2 cylinder, 3 plane), seen by primary rays
}

struct Hit {
    t: f32,
    normal: vec3<f32>,
    index: u32,
    ok: bool,
}

@group(0) @binding(0) var<uniform> params: Params;
@group(0) @binding(1) var<storage, read> objects: array<Object>;
@group(0) @binding(2) var<storage, read> receptors: array<vec4<f32>>; // eye-frame unit direction, aperture (rad)
@group(0) @binding(3) var<storage, read_write> onv: array<f32>;       // RGB interleaved

const NONE: u32 = 0xffffffffu;
const INF: f32 = 3.0e38;
const PI: f32 = 3.14159265358979;
// Offset (m) along the normal for rays leaving a surface: the CPU's 1e-7 m is below f32's
// resolution at 1 m, so 1e-6 m here; the front-face tests make either safe.
const SURFACE_EPSILON: f32 = 1e-6;

const NO_HIT: Hit = Hit(0.0, vec3<f32>(0.0), 0u, false);

// Entry distance into the sphere (c, r), or −1 (origin inside, moving away, or a miss).
fn sphere_entry(o: vec3<f32>, d: vec3<f32>, c: vec3<f32>, r: f32) -> f32 {
    let oc = o - c;
    let b = dot(oc, d);
    let cc = dot(oc, oc) - r * r;
    if (cc <= 0.0 || b >= 0.0) {
        return -1.0;
    }
    let q = oc - b * d;
    let h = r * r - dot(q, q);
    if (h < 0.0) {
        return -1.0;
    }
    return -b - sqrt(h);
}

fn capsule_entry(o: vec3<f32>, d: vec3<f32>, a: vec3<f32>, b: vec3<f32>, r: f32) -> Hit {
    let ba = b - a;
    let oa = o - a;
    let baba = dot(ba, ba);
    let bard = dot(ba, d);
    let baoa = dot(ba, oa);
    // Side, as a circle test in the plane ⊥ ba (the CPU's k0, k1, k2 divided by |ba|²), with
    // the stable discriminant r² − |q|² (q: closest approach): the f64 form h = k1² − k2·k0
    // cancels at silhouettes and would shift them by ~1e-4 rad in f32.
    let op = oa - ba * (baoa / baba);
    let dp = d - ba * (bard / baba);
    let a2 = dot(dp, dp);
    if (a2 > 0.0 && dot(op, op) > r * r) {
        let b2 = dot(op, dp);
        let q = op - dp * (b2 / a2);
        let h = r * r - dot(q, q);
        if (h >= 0.0) {
            let t = (-b2 - sqrt(a2 * h)) / a2;
            let y = baoa + t * bard;
            if (t > 0.0 && y > 0.0 && y < baba) {
                let p = oa + d * t;
                return Hit(t, (p - ba * (y / baba)) / r, 0u, true);
            }
        }
    }
    var best = NO_HIT;
    let ta = sphere_entry(o, d, a, r);
    if (ta >= 0.0) {
        let n = (o + d * ta - a) / r;
        if (-dot(n, ba) >= 0.0) {
            best = Hit(ta, n, 0u, true);
        }
    }
    let tb = sphere_entry(o, d, b, r);
    if (tb >= 0.0) {
        let n = (o + d * tb - b) / r;
        if (dot(n, ba) >= 0.0 && (!best.ok || tb < best.t)) {
            best = Hit(tb, n, 0u, true);
        }
    }
    return best;
}

fn cylinder_entry(o: vec3<f32>, d: vec3<f32>, cx: f32, cz: f32, y0: f32, y1: f32, r: f32) -> Hit {
    let ox = o.x - cx;
    let oz = o.z - cz;
    let radial = ox * ox + oz * oz - r * r;
    let a = d.x * d.x + d.z * d.z;
    if (radial > 0.0 && a > 0.0) {
        let b = ox * d.x + oz * d.z;
        let qx = ox - d.x * (b / a);
        let qz = oz - d.z * (b / a);
        let h = r * r - (qx * qx + qz * qz); // stable form of (b² − a·radial)/a
        if (b < 0.0 && h >= 0.0) {
            let t = (-b - sqrt(a * h)) / a;
            let y = o.y + t * d.y;
            if (y >= y0 && y <= y1) {
                return Hit(t, vec3<f32>((ox + t * d.x) / r, 0.0, (oz + t * d.z) / r), 0u, true);
            }
        }
    }
    var plane_y = y1;
    var ny = 1.0;
    if (o.y > y1 && d.y < 0.0) {
        plane_y = y1;
    } else if (o.y < y0 && d.y > 0.0) {
        plane_y = y0;
        ny = -1.0;
    } else {
        return NO_HIT;
    }
    let t = (plane_y - o.y) / d.y;
    let px = ox + t * d.x;
    let pz = oz + t * d.z;
    if (px * px + pz * pz <= r * r) {
        return Hit(t, vec3<f32>(0.0, ny, 0.0), 0u, true);
    }
    return NO_HIT;
}

// The entry of the ray (o, d) into object `i` closer than t_max (m), as `Shape::hit`.
fn hit_object(i: u32, o: vec3<f32>, d: vec3<f32>, t_max: f32) -> Hit {
    let obj = objects[i];
    // Bounding-sphere rejection, slightly widened against f32 rounding (never changes a hit).
    if (obj.bounds.w >= 0.0) {
        let oc = obj.bounds.xyz - o;
        let along = dot(oc, d);
        let rb = obj.bounds.w * 1.0001 + 1e-6;
        if (along < -rb || along - rb > t_max || dot(oc, oc) - along * along > rb * rb) {
            return NO_HIT;
        }
    }
    var h = NO_HIT;
    switch obj.info.x {
        case 0u: {
            let t = sphere_entry(o, d, obj.g0.xyz, obj.g0.w);
            if (t >= 0.0) {
                h = Hit(t, (o + d * t - obj.g0.xyz) / obj.g0.w, 0u, true);
            }
        }
        case 1u: {
            h = capsule_entry(o, d, obj.g0.xyz, obj.g1.xyz, obj.g0.w);
        }
        case 2u: {
            h = cylinder_entry(o, d, obj.g0.x, obj.g0.z, obj.g0.y, obj.g1.x, obj.g0.w);
        }
        default: {
            let denom = dot(obj.g0.xyz, d);
            let height = dot(obj.g0.xyz, o) - obj.g0.w;
            if (denom < 0.0 && height > 0.0) {
                h = Hit(-height / denom, obj.g0.xyz, 0u, true);
            }
        }
    }
    if (h.ok && h.t > 0.0 && h.t < t_max) {
        h.index = i;
        return h;
    }
    return NO_HIT;
}

// Nearest hit; `primary`: only objects the pupil's viewpoint keeps, and never `skip`.
fn nearest_hit(o: vec3<f32>, d: vec3<f32>, primary: bool, skip: u32) -> Hit {
    var best = NO_HIT;
    var t_max = INF;
    for (var i = 0u; i < params.counts.y; i++) {
        if (primary && (objects[i].info.y == 0u || i == skip)) {
            continue;
        }
        let h = hit_object(i, o, d, t_max);
        if (h.ok) {
            best = h;
            t_max = h.t;
        }
    }
    return best;
}

// Whether anything lies on the shadow ray from p toward the key light.
fn occluded(p: vec3<f32>) -> bool {
    let l = params.key_direction.xyz;
    for (var i = 0u; i < params.counts.y; i++) {
        if (hit_object(i, p, l, INF).ok) {
            return true;
        }
    }
    return false;
}

// Phong (shading.rs): ambient + lit·key·(diffuse + white specular).
fn phong(obj: Object, n: vec3<f32>, d: vec3<f32>, lit: bool) -> vec3<f32> {
    let c = obj.color.xyz;
    var out = obj.coeffs.x * params.ambient.xyz * c;
    let l = params.key_direction.xyz;
    let n_dot_l = dot(n, l);
    if (lit && n_dot_l > 0.0) {
        let r = n * (2.0 * n_dot_l) - l;
        let r_dot_v = -dot(r, d);
        var spec = 0.0;
        if (r_dot_v > 0.0 && obj.coeffs.z > 0.0) {
            spec = obj.coeffs.z * pow(r_dot_v, obj.coeffs.w);
        }
        out += params.key.xyz * (obj.coeffs.y * n_dot_l * c + spec);
    }
    return out;
}

// `Scene::trace_primary` from the pupil along d, the recursion of `Scene::shade` unrolled:
// colour = (1 − k)·local + k·bounce at each mirror hit.
fn trace_primary(d0: vec3<f32>, skip: u32) -> vec3<f32> {
    var acc = vec3<f32>(0.0);
    var weight = 1.0;
    var o = vec3<f32>(0.0);
    var d = d0;
    var depth = params.counts.w;
    var primary = true;
    loop {
        let h = nearest_hit(o, d, primary, skip);
        primary = false;
        if (!h.ok) {
            acc += weight * params.background.xyz;
            break;
        }
        let obj = objects[h.index];
        let p = o + d * h.t + h.normal * SURFACE_EPSILON;
        let lit = dot(h.normal, params.key_direction.xyz) > 0.0 && !occluded(p);
        let local = phong(obj, h.normal, d, lit);
        let k = obj.color.w;
        if (depth > 0u && k > 0.0) {
            acc += weight * (1.0 - k) * local;
            weight *= k;
            depth -= 1u;
            o = p;
            d = d - h.normal * (2.0 * dot(d, h.normal));
        } else {
            acc += weight * local;
            break;
        }
    }
    return acc;
}

// atan2 to ~1 ulp (Cephes' atanf reduction and polynomial): WGSL's built-in may be off by
// 4096 ulp, i.e. 1e-5 rad at the ball's 0.1 rad, more than a foveal aperture (5e-5 rad) allows.
fn atan_precise(y: f32, x: f32) -> f32 {
    // y, x ≥ 0: atan(y / x) in [0, π/2].
    var z = 0.0;
    var base = 0.0;
    if (y > 2.414213562 * x) {
        z = -x / y;
        base = 0.5 * PI;
    } else if (y > 0.414213562 * x) {
        z = (y - x) / (y + x);
        base = 0.25 * PI;
    } else if (x > 0.0) {
        z = y / x;
    }
    let zz = z * z;
    return base + ((((8.05374449538e-2 * zz - 1.38776856032e-1) * zz + 1.99777106478e-1) * zz - 3.33329491539e-1) * zz * z + z);
}

fn atan2_precise(y: f32, x: f32) -> f32 {
    let a = atan_precise(abs(y), abs(x));
    let b = select(a, PI - a, x < 0.0);
    return select(b, -b, y < 0.0);
}

// (sin x, cos x) to ~1 ulp for |x| ≤ 2π (Cephes' sinf/cosf polynomials on |r| ≤ π/4 after
// removing quarter turns, π/2 split in two for the reduction). WGSL's built-ins may be off by
// 2^-11 absolute, and SwiftShader's are: enough to move the ray aimed just inside a grazed
// ball's silhouette off it, and the photoreceptor would lose the ball.
fn sin_cos_precise(x: f32) -> vec2<f32> {
    let k = round(x * (2.0 / PI));
    let r = (x - k * 1.5707963705062866) + k * 4.371139000186243e-8;
    let r2 = r * r;
    let s = r + r * r2 * (-1.6666654611e-1 + r2 * (8.3321608736e-3 + r2 * -1.9515295891e-4));
    let c = 1.0 - 0.5 * r2 + r2 * r2 * (4.166664568298827e-2 + r2 * (-1.388731625493765e-3 + r2 * 2.443315711809948e-5));
    let quadrant = ((i32(k) % 4) + 4) % 4;
    switch quadrant {
        case 0: { return vec2<f32>(s, c); }
        case 1: { return vec2<f32>(c, -s); }
        case 2: { return vec2<f32>(-s, -c); }
        default: { return vec2<f32>(-c, s); }
    }
}

// x − sin x, with its series where the difference cancels (x < 0.5).
fn x_minus_sin(x: f32) -> f32 {
    if (x < 0.5) {
        let x2 = x * x;
        return x * x2 / 6.0 * (1.0 - x2 / 20.0 * (1.0 - x2 / 42.0 * (1.0 - x2 / 72.0)));
    }
    return x - sin_cos_precise(x).x;
}

// `covered_fraction` (onv.rs): the share of the aperture disc (radius a) covered by the
// ball's disc (radius b) at centre distance dd, as two circular segments r²/2·(2α − sin 2α)
// with half-angles α from the triangle (a, b, dd).
fn covered_fraction(a: f32, b: f32, dd: f32) -> f32 {
    if (dd >= a + b) {
        return 0.0;
    }
    if (dd <= b - a) {
        return 1.0;
    }
    if (dd <= a - b) {
        return (b * b) / (a * a);
    }
    let q = sqrt(max((-dd + a + b) * (dd + a - b) * (dd - a + b) * (dd + a + b), 0.0));
    let alpha_a = atan2_precise(q, (dd - b) * (dd + b) + a * a);
    let alpha_b = atan2_precise(q, (dd - a) * (dd + a) + b * b);
    let ratio = b / a;
    let w = (x_minus_sin(2.0 * alpha_a) + ratio * ratio * x_minus_sin(2.0 * alpha_b)) / (2.0 * PI);
    return clamp(w, 0.0, 1.0);
}

@compute @workgroup_size(64)
fn main(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(num_workgroups) groups: vec3<u32>) {
    let k = gid.x + gid.y * groups.x * 64u;
    if (k >= params.counts.x) {
        return;
    }
    let receptor = receptors[k];
    let d_eye = receptor.xyz;
    let aperture = receptor.w;
    let dir = params.eye_to_world * d_eye;
    var color = vec3<f32>(0.0);
    var done = false;
    let ball = params.counts.z;
    if (ball != NONE) {
        let axis = params.ball.xyz;
        let radius = params.ball.w;
        let normal = cross(d_eye, axis);
        let delta = atan2_precise(length(normal), dot(d_eye, axis));
        if (delta < min(aperture + radius, PI)) {
            var w = 0.0;
            if (aperture > 0.0) {
                w = covered_fraction(aperture, radius, delta);
            } else if (delta < radius) {
                w = 1.0;
            }
            if (w > 0.0) {
                // Toward the middle of the covered lens, along the great circle to the ball.
                let gamma = 0.5 * (max(delta - radius, -aperture) + min(aperture, delta + radius));
                let side = cross(normal, d_eye);
                let side_len = length(side);
                var toward = d_eye;
                if (side_len > 1e-12) {
                    let sc = sin_cos_precise(gamma);
                    toward = d_eye * sc.y + side * (sc.x / side_len);
                }
                let on_ball = trace_primary(params.eye_to_world * toward, NONE);
                if (w >= 1.0) {
                    color = on_ball;
                } else {
                    color = w * on_ball + (1.0 - w) * trace_primary(dir, ball);
                }
                done = true;
            }
        }
    }
    if (!done) {
        color = trace_primary(dir, NONE);
    }
    color = clamp(color, vec3<f32>(0.0), vec3<f32>(1.0));
    onv[3u * k] = color.x;
    onv[3u * k + 1u] = color.y;
    onv[3u * k + 2u] = color.z;
}
