//! The parsed bodies, cables and trajectory put together as a cdpr scene, in cdpr's axes
//! (see [`JointType::axes`]), with the notes that say where each value came from.

use super::bodies::{self, Body, Coordinates};
use super::cables::{self, CableSet};
use super::joint::JointType;
use super::trajectories;
use super::{DEFAULT_EA, ImportOptions, Imported, MIN_BOX_SIDE, Sources, Warning};
use crate::error::{ImportError, Place};
use cdpr_model::{Aabb, Cable, NamedPose, Platform, Robot, Scene, SceneError, Task};
use nalgebra::{Matrix3, Vector3};

/// CASPR's gravity, world frame (z up), m/s².
const CASPR_GRAVITY: Vector3<f64> = Vector3::new(0.0, 0.0, -9.81);

/// The default platform box: the smallest box centred on the platform frame's origin
/// that holds every attachment point `b_i`, each full side at least [`MIN_BOX_SIDE`]:
/// `side_k = max(2·maxᵢ |b_ik|, 0.01 m)`.
///
/// # Example
/// ```
/// use cdpr_import::caspr::default_platform_box;
/// use nalgebra::Vector3;
/// let b = [Vector3::new(-0.06, 0.06, 0.0), Vector3::new(0.06, -0.05, 0.0)];
/// let size = default_platform_box(&b);
/// assert!((size - Vector3::new(0.12, 0.12, 0.01)).norm() < 1e-15);
/// ```
pub fn default_platform_box(attachments: &[Vector3<f64>]) -> Vector3<f64> {
    Vector3::from_fn(|k, _| {
        let reach = attachments.iter().map(|b| b[k].abs()).fold(0.0, f64::max);
        (2.0 * reach).max(MIN_BOX_SIDE)
    })
}

/// The import behind [`super::import`] and [`super::import_files`].
pub(crate) fn import(
    bodies_xml: &str,
    cables_xml: &str,
    options: &ImportOptions<'_>,
    sources: &Sources,
) -> Result<Imported, ImportError> {
    check_options(options)?;
    let mut warnings = Vec::new();
    let body = bodies::parse(bodies_xml, &mut warnings)?;
    let set = cables::parse(cables_xml, options.cable_set, &body.com)?;
    let joint = body.joint;
    let axes = joint.axes();
    let robot = robot(&body, &set, options, &mut warnings);
    robot.validate().map_err(|e| {
        // A tensor no rigid body has is the `<inertia>` element's fault.
        let place = match (&body.inertia, SceneError::Invalid(e.clone()).path()) {
            (Some((_, place)), Some(path)) if path.starts_with("robot.platform.inertia") => {
                place.clone()
            }
            _ => set.place.clone(),
        };
        ImportError::Scene {
            place,
            source: SceneError::Invalid(e),
        }
    })?;

    let mut poses: Vec<(NamedPose, Place)> = Vec::new();
    if let Some(q) = &body.q_initial {
        poses.push((named("q_initial", joint, q, &body), q.place.clone()));
    }
    let mut task = None;
    if let Some(id) = options.trajectory {
        let text = options.trajectories_xml.ok_or(ImportError::Option {
            name: "trajectory",
            message: format!("trajectory `{id}` asked for without a trajectories file"),
        })?;
        let (points, place) = trajectories::parse(text, id, joint.coordinates())?;
        for (k, point) in points.iter().enumerate() {
            let name = format!("{id} point {}", k + 1);
            poses.push((named(&name, joint, point, &body), point.place.clone()));
        }
        if options.trajectory_as_task {
            task = Some(trajectory_task(
                id,
                joint,
                &points,
                &body,
                place,
                &mut warnings,
            )?);
        }
    }
    for (pose, place) in &poses {
        robot
            .kinematics(&pose.pose())
            .map_err(|e| ImportError::Scene {
                place: place.clone(),
                source: SceneError::Invalid(e),
            })?;
    }
    let workspace = workspace(&body, &axes, &mut warnings);
    let notes = notes(&body, &set, options, sources);

    let value = serde_json::json!({
        "notes": notes,
        "robot": robot,
        "workspace": workspace,
        "task": task,
        "poses": poses.into_iter().map(|(p, _)| p).collect::<Vec<_>>(),
    });
    let mut value = value;
    if let Some(map) = value.as_object_mut() {
        map.retain(|_, v| !v.is_null());
    }
    let scene = Scene::from_json_str(&value.to_string()).map_err(|source| ImportError::Scene {
        place: body.place.clone(),
        source,
    })?;
    Ok(Imported {
        scene,
        joint,
        cable_set: set.id,
        warnings,
    })
}

fn check_options(options: &ImportOptions<'_>) -> Result<(), ImportError> {
    if let Some(ea) = options.ea {
        if !(ea.is_finite() && ea > 0.0) {
            return Err(ImportError::Option {
                name: "ea",
                message: format!("must be a finite number > 0 N, got {ea}"),
            });
        }
    }
    if let Some(size) = options.platform_box {
        if !size.iter().all(|s| s.is_finite() && *s > 0.0) {
            return Err(ImportError::Option {
                name: "platform_box",
                message: format!(
                    "every side must be a finite number > 0 m, got [{}, {}, {}]",
                    size.x, size.y, size.z
                ),
            });
        }
    }
    if options.trajectories_xml.is_some() && options.trajectory.is_none() {
        return Err(ImportError::Option {
            name: "trajectory",
            message: "a trajectories file was given without the id of the trajectory to import"
                .into(),
        });
    }
    if options.trajectory_as_task && options.trajectory.is_none() {
        return Err(ImportError::Option {
            name: "trajectory_as_task",
            message: "needs a trajectory".into(),
        });
    }
    Ok(())
}

/// The robot in cdpr's axes; warns about the defaults it fills in.
fn robot(
    body: &Body,
    set: &CableSet,
    options: &ImportOptions<'_>,
    warnings: &mut Vec<Warning>,
) -> Robot {
    let axes = body.joint.axes();
    let ea = options.ea.unwrap_or_else(|| {
        warnings.push(Warning {
            place: None,
            message: format!(
                "robot.cables[*].ea: CASPR's ideal cables are rigid and give no axial \
                 stiffness; set to the default {DEFAULT_EA:e} N (only stiffness results \
                 depend on it; choose it with --ea)"
            ),
        });
        DEFAULT_EA
    });
    let cables: Vec<Cable> = set
        .cables
        .iter()
        .map(|c| {
            Cable::new(
                axes * c.anchor,
                axes * c.attachment,
                c.force_min,
                c.force_max,
            )
            .with_ea(ea)
        })
        .collect();
    let attachments: Vec<Vector3<f64>> = cables.iter().map(|c| c.attachment).collect();
    let box_size = options.platform_box.unwrap_or_else(|| {
        let size = default_platform_box(&attachments);
        let mut message = format!(
            "robot.platform.box: CASPR models have no platform shape; set to [{}, {}, {}] m, \
             the smallest box centred on the platform frame's origin that holds every \
             attachment point (sides at least {MIN_BOX_SIDE} m); only collision checks use \
             it (choose it with --platform-box)",
            short(size.x),
            short(size.y),
            short(size.z)
        );
        let lo = attachments
            .iter()
            .fold(Vector3::repeat(f64::INFINITY), |a, b| a.inf(b));
        let hi = attachments
            .iter()
            .fold(Vector3::repeat(f64::NEG_INFINITY), |a, b| a.sup(b));
        let off_centre = (0..3).any(|k| (lo[k] + hi[k]).abs() > 0.02 * size[k]);
        if off_centre {
            message.push_str(&format!(
                "; the attachments span [{}, {}, {}]..[{}, {}, {}] m, off the origin, so the \
                 box reaches beyond them",
                short(lo.x),
                short(lo.y),
                short(lo.z),
                short(hi.x),
                short(hi.y),
                short(hi.z)
            ));
        }
        warnings.push(Warning {
            place: None,
            message,
        });
        size
    });
    let platform = Platform::new(body.mass, axes * body.com).with_box(box_size);
    let platform = match &body.inertia {
        // The link frame turned into cdpr's axes: `Q·I·Qᵀ`.
        Some((i, _)) => platform.with_inertia(axes * i * axes.transpose()),
        None => platform,
    };
    Robot::new(
        format!("{}, CASPR cable set {}", body.name, set.id),
        body.joint.motion(),
        platform,
        cables,
    )
    .with_gravity(axes * CASPR_GRAVITY)
}

/// A named pose of CASPR coordinates.
fn named(name: &str, joint: JointType, q: &Coordinates, body: &Body) -> NamedPose {
    let pose = joint.pose(&q.q, &body.parent_location);
    NamedPose {
        name: name.to_owned(),
        position: pose.position,
        euler_deg: pose.euler.map(f64::to_degrees),
    }
}

/// The task from a trajectory's first point to its last, at their common orientation.
fn trajectory_task(
    id: &str,
    joint: JointType,
    points: &[Coordinates],
    body: &Body,
    place: Place,
    warnings: &mut Vec<Warning>,
) -> Result<Task, ImportError> {
    let [first, .., last] = points else {
        return Err(ImportError::Invalid {
            place,
            element: "points".into(),
            message: format!("trajectory `{id}` has one point: a task needs a start and a goal"),
        });
    };
    let start = joint.pose(&first.q, &body.parent_location);
    let goal = joint.pose(&last.q, &body.parent_location);
    let turn: Matrix3<f64> = start.rotation().transpose() * goal.rotation();
    if (turn - Matrix3::identity()).norm() > 1e-12 {
        return Err(ImportError::Invalid {
            place: last.place.clone(),
            element: "q".into(),
            message: format!(
                "a task holds one orientation, but trajectory `{id}` ends at another than it \
                 starts: import its points as named poses only"
            ),
        });
    }
    if points.len() > 2 {
        warnings.push(Warning {
            place: Some(place),
            message: format!(
                "task: from trajectory `{id}`'s first point to its last; the {} points \
                 between are named poses only",
                points.len() - 2
            ),
        });
    }
    Ok(Task {
        start: start.position,
        goal: goal.position,
        euler_deg: start.euler.map(f64::to_degrees),
    })
}

/// The workspace box from `q_min`/`q_max`'s translations, in cdpr's axes.
fn workspace(body: &Body, axes: &Matrix3<f64>, warnings: &mut Vec<Warning>) -> Option<Aabb> {
    let joint = body.joint;
    let Some((lo, hi)) = &body.bounds else {
        warnings.push(Warning {
            place: Some(body.joint_place.clone()),
            message: "workspace: the joint has no q_min and q_max: no workspace box".into(),
        });
        return None;
    };
    let offset = axes * body.parent_location;
    let a = axes * joint.translation(lo) + offset;
    let b = axes * joint.translation(hi) + offset;
    // A planar joint's third axis is 0 · ∞ = NaN for infinite bounds: test every entry.
    if !(a.iter().chain(b.iter())).all(|v| v.is_finite()) {
        warnings.push(Warning {
            place: Some(body.joint_place.clone()),
            message: "workspace: q_min or q_max is not finite: no workspace box".into(),
        });
        return None;
    }
    Some(Aabb::new(a.inf(&b), a.sup(&b)))
}

/// What the scene's `notes` say about its source and every departure from it.
fn notes(
    body: &Body,
    set: &CableSet,
    options: &ImportOptions<'_>,
    sources: &Sources,
) -> Vec<String> {
    let file = |name: &Option<String>, what: &str| {
        name.as_ref()
            .map_or_else(|| format!("its {what} XML"), |n| n.clone())
    };
    let mut from = format!(
        "{} and {}",
        file(&sources.bodies, "bodies"),
        file(&sources.cables, "cables")
    );
    if let Some(id) = options.trajectory {
        from.push_str(&format!(
            ", trajectory `{id}` of {}",
            file(&sources.trajectories, "trajectories")
        ));
    }
    let mut notes = vec![format!(
        "Source: CASPR's model library (BSD-3-Clause, see the LICENSE that comes with the \
         files), imported by `cdpr import caspr` from {from}: link `{}`, cable set `{}`.",
        body.name, set.id
    )];
    notes.push(joint_note(body.joint));
    if body.parent_location != Vector3::zeros() {
        let p = body.parent_location;
        notes.push(format!(
            "The joint sits at CASPR's parent location ({}, {}, {}) m: every position is \
             offset by it.",
            short(p.x),
            short(p.y),
            short(p.z)
        ));
    }
    notes.push(
        "The platform frame is CASPR's joint frame; poses place its origin and moments are \
         taken about it (CASPR takes them about the COM: the same statics)."
            .into(),
    );
    if set.cables.iter().any(|c| c.from_com) {
        notes.push(
            "Attachments given from the COM (attachment_reference=\"com\") are moved to the \
             joint frame: b = com_location + location."
                .into(),
        );
    }
    notes.push(
        "t_min and t_max are CASPR's force_min and force_max; gravity is CASPR's 9.81 m/s^2 \
         along -z."
            .into(),
    );
    notes.push(match options.ea {
        Some(ea) => {
            format!("Cable EA = {ea:e} N, given at import (CASPR's ideal cables are rigid).")
        }
        None => format!(
            "Departure: CASPR's ideal cables are rigid and give no EA; {DEFAULT_EA:e} N is \
             cdpr's documented default (only stiffness depends on it)."
        ),
    });
    notes.push(match options.platform_box {
        Some(_) => {
            "The platform box was given at import (CASPR models have no platform shape).".into()
        }
        None => "Departure: CASPR models have no platform shape; the box is cdpr's default, the \
                 smallest one centred on the platform frame's origin holding every attachment \
                 (for collision checks only)."
            .into(),
    });
    if body.inertia.is_some() {
        notes.push(
            "The inertia is CASPR's <inertia ref=\"com\">, about the centre of mass in the \
             link frame (the platform frame)."
                .into(),
        );
    }
    notes.push(
        "Not imported (statics does not need them): the angle limits of q_min and q_max, \
         end_location."
            .into(),
    );
    notes
}

/// The note on the joint's mapping.
fn joint_note(joint: JointType) -> String {
    match joint {
        JointType::SpatialEulerXyz => {
            "Joint SPATIAL_EULER_XYZ -> spatial6. CASPR's q = (x, y, z, α, β, γ) has \
             R = Rx(α)·Ry(β)·Rz(γ); each pose here is the same rotation written in cdpr's \
             R = Rz(γ)·Ry(β)·Rx(α) (converted through the matrix), so every attachment is at \
             the same world point."
                .into()
        }
        JointType::TranslationalXyz => {
            "Joint T_XYZ -> translational3: q = (x, y, z) at the identity orientation.".into()
        }
        JointType::PlanarXy => {
            "Joint PLANAR_XY -> planar3: q = (x, y, θ) is the pose (x, y, 0 m; 0, 0, θ).".into()
        }
        JointType::PlanarYz => {
            "Joint PLANAR_YZ -> planar3 in the turned axes (x', y', z') = (y, z, x), a \
             proper rotation: anchors, attachments, the COM and gravity are written in them; \
             q = (y, z, θ) is the pose (y, z, 0 m; 0, 0, θ), Rx(θ) becoming Rz(θ)."
                .into()
        }
        JointType::PlanarXz => {
            "Joint PLANAR_XZ -> planar3 in the turned axes (x', y', z') = (x, z, -y), a \
             proper rotation: anchors, attachments, the COM and gravity are written in them; \
             q = (x, z, θ) is the pose (x, z, 0 m; 0, 0, -θ), Ry(θ) becoming \
             Rz(-θ)."
                .into()
        }
    }
}

/// A number with at most six decimals and no trailing zeros.
fn short(v: f64) -> String {
    let s = format!("{v:.6}");
    let s = s.trim_end_matches('0').trim_end_matches('.');
    if s == "-0" { "0".into() } else { s.into() }
}
