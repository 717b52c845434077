//! URDF export of the skeleton, for Pinocchio, RViz and other URDF tools.
//!
//! Every body becomes a link and every joint a `revolute` joint (`continuous` where the
//! range is unbounded); a 3-DOF joint is therefore three revolute joints through one point
//! with massless links between them, exactly as the simulator models it, so joint names and
//! q order match one to one. The fixed torso, pelvis and shoulder girdle are the root link
//! `torso`, fixed to the world. Gravity is not part of URDF: the simulator's is `GRAVITY`
//! = 9.81 m/s² along −Y (world +Y up), so a Pinocchio user sets `model.gravity.linear =
//! [0, −9.81, 0]`. The range-of-motion limits are written as joint limits; joint springs,
//! damping and contacts have no URDF element and are omitted.

use std::fmt::Write;

use nalgebra::{Rotation3, Unit};

use crate::dynamics::{Capsule, Model};
use crate::spatial::{Mat3, Vec3};

/// The rotation taking +Z to the unit vector `d` (for cylinders along a capsule).
pub(crate) fn rotation_z_to(d: &Vec3) -> Rotation3<f64> {
    Rotation3::rotation_between(&Vec3::z(), d).unwrap_or_else(|| Rotation3::from_axis_angle(&Unit::new_normalize(Vec3::x()), std::f64::consts::PI))
}

fn xyz(v: &Vec3) -> String {
    format!("{} {} {}", v.x, v.y, v.z)
}

fn rpy(r: &Mat3) -> String {
    let (roll, pitch, yaw) = Rotation3::from_matrix_unchecked(*r).euler_angles();
    format!("{roll:.12} {pitch:.12} {yaw:.12}")
}

fn capsule_visual(out: &mut String, c: &Capsule) {
    let d = c.b - c.a;
    let length = d.norm();
    let mid = (c.a + c.b) * 0.5;
    if length > 1e-9 {
        let rot = rotation_z_to(&(d / length));
        let _ = writeln!(out, r#"    <visual><origin xyz="{}" rpy="{}"/><geometry><cylinder radius="{:.4}" length="{:.4}"/></geometry></visual>"#, xyz(&mid), rpy(rot.matrix()), c.radius, length);
    }
    for end in [c.a, c.b] {
        let _ = writeln!(out, r#"    <visual><origin xyz="{}"/><geometry><sphere radius="{:.4}"/></geometry></visual>"#, xyz(&end), c.radius);
        if length <= 1e-9 {
            break;
        }
    }
}

/// The skeleton as a URDF document (a string of XML).
pub fn to_urdf(model: &Model) -> String {
    let mut out = String::new();
    out.push_str("<?xml version=\"1.0\"?>\n<!-- Homunculus seated human, exported by homunculus_sim. SI units; world +Y up, the human faces +Z. -->\n");
    out.push_str("<robot name=\"homunculus\">\n  <link name=\"world\"/>\n  <link name=\"torso\">\n");
    for c in &model.fixed_shapes {
        capsule_visual(&mut out, c);
    }
    out.push_str("  </link>\n  <joint name=\"torso_fixed\" type=\"fixed\"><parent link=\"world\"/><child link=\"torso\"/></joint>\n");
    for body in &model.bodies {
        let _ = writeln!(out, "  <link name=\"{}\">", body.name);
        let inertia = &body.inertia;
        if inertia.mass > 0.0 {
            let i = &inertia.inertia_com;
            let _ = writeln!(
                out,
                r#"    <inertial><origin xyz="{}"/><mass value="{}"/><inertia ixx="{}" ixy="{}" ixz="{}" iyy="{}" iyz="{}" izz="{}"/></inertial>"#,
                xyz(&inertia.com),
                inertia.mass,
                i[(0, 0)], i[(0, 1)], i[(0, 2)], i[(1, 1)], i[(1, 2)], i[(2, 2)]
            );
        }
        if let Some(c) = &body.shape {
            capsule_visual(&mut out, c);
        }
        out.push_str("  </link>\n");
        let parent = body.parent.map_or("torso", |p| model.bodies[p].name.as_str());
        let s = &body.spring;
        let bounded = s.lower.is_finite() && s.upper.is_finite();
        let _ = writeln!(out, "  <joint name=\"{}\" type=\"{}\">", body.joint_name, if bounded { "revolute" } else { "continuous" });
        let placement = &body.placement;
        // The joint frame's pose in the parent: translation r, rotation Eᵀ.
        let _ = writeln!(out, "    <origin xyz=\"{}\" rpy=\"{}\"/>", xyz(&placement.trans), rpy(&placement.rot.transpose()));
        let _ = writeln!(out, "    <parent link=\"{parent}\"/><child link=\"{}\"/>", body.name);
        let _ = writeln!(out, "    <axis xyz=\"{}\"/>", xyz(&body.axis));
        if bounded {
            let _ = writeln!(out, "    <limit lower=\"{}\" upper=\"{}\" effort=\"500\" velocity=\"50\"/>", s.lower, s.upper);
        }
        let _ = writeln!(out, "    <dynamics damping=\"{}\"/>", s.damping);
        out.push_str("  </joint>\n");
    }
    out.push_str("</robot>\n");
    out
}
