//! MJCF export of the skeleton, for MuJoCo.
//!
//! The body tree follows the simulator's, but a 3-DOF joint becomes one MuJoCo body with three
//! `hinge` joints (MuJoCo composes the joints of a body in order, each axis in the frame
//! rotated by the previous ones — the same kinematics as the simulator's massless
//! intermediate bodies, which MuJoCo would reject as moving bodies without mass). Joint names
//! and q order match the simulator's. Joint springs (`stiffness`, `springref`), damping and the
//! range-of-motion limits (`range`, soft) are included; the seat and floor are planes and
//! boxes with MuJoCo's own contact model. Gravity is −9.81 m/s² along Y.

use std::fmt::Write;

use nalgebra::UnitQuaternion;

use crate::dynamics::{Capsule, Model};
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

/// The skeleton as an MJCF document (a string of XML).
pub fn to_mjcf(model: &Model) -> String {
    let mut out = String::new();
    out.push_str("<!-- Homunculus seated human, exported by homunculus_sim. SI units; world +Y up, the human faces +Z. -->\n");
    out.push_str("<mujoco model=\"homunculus\">\n  <compiler angle=\"radian\" inertiafromgeom=\"false\" autolimits=\"true\"/>\n");
    out.push_str("  <option timestep=\"0.001\" gravity=\"0 -9.81 0\" integrator=\"implicitfast\"/>\n");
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
    // Each MuJoCo body is a run of joints ending at a body with mass or children elsewhere.
    let n = model.nv();
    let children = |i: usize| (0..n).filter(move |&j| model.bodies[j].parent == Some(i));
    // A body "merges" into its parent's MuJoCo body when its placement is the identity and it
    // is the only child of a massless, shapeless parent.
    let merges = |i: usize| -> bool {
        let b = &model.bodies[i];
        match b.parent {
            Some(p) => {
                let pb = &model.bodies[p];
                pb.inertia.mass == 0.0 && pb.shape.is_none() && children(p).count() == 1 && b.placement.trans.norm() == 0.0 && b.placement.rot == Mat3::identity()
            }
            None => false,
        }
    };
    fn emit(model: &Model, out: &mut String, i: usize, depth: usize, merges: &dyn Fn(usize) -> bool) {
        let indent = "  ".repeat(depth + 2);
        // Collect the run i, i', i'' … of bodies merged into one MuJoCo body.
        let mut run = vec![i];
        loop {
            let last = *run.last().unwrap();
            match (0..model.nv()).find(|&j| model.bodies[j].parent == Some(last) && merges(j)) {
                Some(j) => run.push(j),
                None => break,
            }
        }
        let last = *run.last().unwrap();
        let b0 = &model.bodies[i];
        let _ = writeln!(out, r#"{indent}<body name="{}" pos="{}" quat="{}">"#, model.bodies[last].name, v3(&b0.placement.trans), quat(&b0.placement.rot.transpose()));
        for &j in &run {
            let b = &model.bodies[j];
            let s = &b.spring;
            let range = if s.lower.is_finite() && s.upper.is_finite() { format!(r#" range="{} {}""#, s.lower, s.upper) } else { String::new() };
            let _ = writeln!(
                out,
                r#"{indent}  <joint name="{}" type="hinge" axis="{}" stiffness="{}" springref="{}" damping="{}"{range}/>"#,
                b.joint_name, v3(&b.axis), s.stiffness, s.rest, s.damping
            );
        }
        let body = &model.bodies[last];
        let inertia = &body.inertia;
        if inertia.mass > 0.0 {
            let m = &inertia.inertia_com;
            let _ = writeln!(
                out,
                r#"{indent}  <inertial pos="{}" mass="{}" fullinertia="{} {} {} {} {} {}"/>"#,
                v3(&inertia.com), inertia.mass, m[(0, 0)], m[(1, 1)], m[(2, 2)], m[(0, 1)], m[(0, 2)], m[(1, 2)]
            );
        }
        if let Some(c) = &body.shape {
            capsule_geom(out, &format!("{indent}  "), c, true);
        }
        for j in (0..model.nv()).filter(|&j| model.bodies[j].parent == Some(last)) {
            emit(model, out, j, depth + 1, merges);
        }
        let _ = writeln!(out, "{indent}</body>");
    }
    for root in (0..n).filter(|&i| model.bodies[i].parent.is_none()) {
        emit(model, &mut out, root, 0, &merges);
    }
    out.push_str("  </worldbody>\n</mujoco>\n");
    out
}
