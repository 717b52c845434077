//! MJCF export of the skeleton, for MuJoCo.
//!
//! The body tree is the simulator's, one MuJoCo body with one `hinge` joint per simulator
//! body; the massless intermediate bodies of 3-DOF joints get a negligible mass (MuJoCo
//! rejects massless moving bodies), so joint names, q order and dynamics match. Muscles
//! become spatial tendons through sites with MuJoCo `muscle` actuators of the same peak force
//! and optimal length (MuJoCo's muscle curves are its own, not thesis eq. 3.6–3.7). Joint springs (`stiffness`, `springref`), damping and the
//! range-of-motion limits (`range`, soft) are included; the seat and floor are planes and
//! boxes with MuJoCo's own contact model. Gravity is the model's, `GRAVITY` (9.81 m/s²) along −Y.

use std::fmt::Write;

use nalgebra::UnitQuaternion;

use crate::dynamics::{Capsule, Model};
use crate::muscle::{hill, Muscles};
use crate::spatial::{Mat3, Vec3};

fn v3(v: &Vec3) -> String {
    format!("{} {} {}", v.x, v.y, v.z)
}

fn quat(r: &Mat3) -> String {
    let q = UnitQuaternion::from_matrix(r);
    format!("{} {} {} {}", q.w, q.i, q.j, q.k)
}

fn capsule_geom(out: &mut String, indent: &str, c: &Capsule, contact: bool) {
    let (cont, aff) = if contact { (1, 1) } else { (0, 0) };
    if (c.b - c.a).norm() > 1e-9 {
        let _ = writeln!(out, r#"{indent}<geom type="capsule" fromto="{} {}" size="{:.4}" contype="{cont}" conaffinity="{aff}" mass="0"/>"#, v3(&c.a), v3(&c.b), c.radius);
    } else {
        let _ = writeln!(out, r#"{indent}<geom type="sphere" pos="{}" size="{:.4}" contype="{cont}" conaffinity="{aff}" mass="0"/>"#, v3(&c.a), c.radius);
    }
}

/// Mass given to massless intermediate bodies in MJCF (kg).
pub const MASSLESS_KG: f64 = 1e-10;
/// Rotational inertia given to massless intermediate bodies in MJCF (kg·m²).
pub const MASSLESS_INERTIA: f64 = 1e-13;

/// The skeleton (and, if given, the muscles as spatial tendons through sites driven by muscle
/// actuators) as an MJCF document (a string of XML).
pub fn to_mjcf(model: &Model, muscles: Option<&Muscles>) -> String {
    let mut out = String::new();
    out.push_str("<!-- Homunculus seated human, exported by homunculus_sim. SI units; world +Y up, the human faces +Z. -->\n");
    out.push_str("<mujoco model=\"homunculus\">\n  <compiler angle=\"radian\" inertiafromgeom=\"false\" autolimits=\"true\"/>\n");
    let g = model.gravity;
    let _ = writeln!(out, r#"  <option timestep="0.001" gravity="{} {} {}" integrator="implicitfast"/>"#, g.x, g.y, g.z);
    out.push_str("  <default><geom rgba=\"0.9 0.87 0.8 1\"/></default>\n  <worldbody>\n");
    out.push_str("    <light pos=\"0 3 2\" dir=\"0 -1 -0.5\"/>\n");
    for s in &model.supports {
        if s.extent.is_finite() {
            let _ = writeln!(out, r#"    <geom name="seat" type="cylinder" pos="{:.4} {:.4} {:.4}" zaxis="0 1 0" size="{:.4} 0.02" rgba="0.5 0.3 0.15 1"/>"#, s.center_x, s.height - 0.02, s.center_z, s.extent);
        } else {
            let _ = writeln!(out, r#"    <geom name="floor" type="plane" pos="0 {:.4} 0" zaxis="0 1 0" size="5 5 0.1" rgba="0.8 0.8 0.8 1"/>"#, s.height);
        }
    }
    for c in &model.fixed_shapes {
        capsule_geom(&mut out, "    ", c, false);
    }
    // Muscle path points as sites, grouped by body (None = the fixed torso, in the worldbody).
    let mut sites: Vec<Vec<(String, Vec3)>> = vec![Vec::new(); model.nv() + 1];
    if let Some(m) = muscles {
        for (def, path) in m.defs.iter().zip(&m.paths) {
            for (k, p) in path.points.iter().enumerate() {
                sites[p.body.map_or(model.nv(), |b| b)].push((format!("{}_{k}", def.name), p.point));
            }
        }
    }
    for (name, p) in &sites[model.nv()] {
        let _ = writeln!(out, r#"    <site name="{name}" pos="{}" size="0.003"/>"#, v3(p));
    }
    fn emit(model: &Model, sites: &[Vec<(String, Vec3)>], out: &mut String, i: usize, depth: usize) {
        let indent = "  ".repeat(depth + 2);
        let b = &model.bodies[i];
        let _ = writeln!(out, r#"{indent}<body name="{}" pos="{}" quat="{}">"#, b.name, v3(&b.placement.trans), quat(&b.placement.rot.transpose()));
        let s = &b.spring;
        let range = if s.lower.is_finite() && s.upper.is_finite() { format!(r#" range="{} {}""#, s.lower, s.upper) } else { String::new() };
        let _ = writeln!(out, r#"{indent}  <joint name="{}" type="hinge" axis="{}" stiffness="{}" springref="{}" damping="{}"{range}/>"#, b.joint_name, v3(&b.axis), s.stiffness, s.rest, s.damping);
        let inertia = &b.inertia;
        if inertia.mass > 0.0 {
            let m = &inertia.inertia_com;
            let _ = writeln!(out, r#"{indent}  <inertial pos="{}" mass="{}" fullinertia="{} {} {} {} {} {}"/>"#, v3(&inertia.com), inertia.mass, m[(0, 0)], m[(1, 1)], m[(2, 2)], m[(0, 1)], m[(0, 2)], m[(1, 2)]);
        } else {
            // MuJoCo rejects moving bodies without mass: a negligible one (changes M by < 1e-10).
            let _ = writeln!(out, r#"{indent}  <inertial pos="0 0 0" mass="{MASSLESS_KG}" diaginertia="{MASSLESS_INERTIA} {MASSLESS_INERTIA} {MASSLESS_INERTIA}"/>"#);
        }
        if let Some(c) = &b.shape {
            capsule_geom(out, &format!("{indent}  "), c, true);
        }
        for (name, p) in &sites[i] {
            let _ = writeln!(out, r#"{indent}  <site name="{name}" pos="{}" size="0.003"/>"#, v3(p));
        }
        for j in (0..model.nv()).filter(|&j| model.bodies[j].parent == Some(i)) {
            emit(model, sites, out, j, depth + 1);
        }
        let _ = writeln!(out, "{indent}</body>");
    }
    for root in (0..model.nv()).filter(|&i| model.bodies[i].parent.is_none()) {
        emit(model, &sites, &mut out, root, 0);
    }
    out.push_str("  </worldbody>\n");
    if let Some(m) = muscles {
        out.push_str("  <tendon>\n");
        for (def, path) in m.defs.iter().zip(&m.paths) {
            let _ = writeln!(out, r#"    <spatial name="{}" width="0.002">"#, def.name);
            for k in 0..path.points.len() {
                let _ = writeln!(out, r#"      <site site="{}_{k}"/>"#, def.name);
            }
            out.push_str("    </spatial>\n");
        }
        out.push_str("  </tendon>\n  <actuator>\n");
        for (def, p) in m.defs.iter().zip(&m.params) {
            // MuJoCo's own muscle model, with the same peak force and optimal length l0
            // (lengthrange chosen so that MuJoCo's L0 equals l0 for range 0.75–1.05).
            let l0 = p.rest_length;
            let _ = writeln!(
                out,
                r#"    <muscle name="{}" tendon="{}" force="{}" lengthrange="{} {}" range="0.75 1.05"/>"#,
                def.name, def.name, hill::SPECIFIC_TENSION * def.strength, 0.75 * l0, 1.05 * l0
            );
        }
        out.push_str("  </actuator>\n");
    }
    out.push_str("</mujoco>\n");
    out
}
