//! What the page's time slider steps through: samples along the path (a run's points, a
//! plan's shortened path, or one pose), each with the anchors in use, and what cdpr
//! computes there — attachment points, tensions, clearances and which cables come closer
//! than D_min to an obstacle. The page interpolates nothing: it shows the sample nearest
//! to the slider.

use super::inputs::Run;
use cdpr_collide::Collider;
use cdpr_model::{Pose, Robot, Scene};
use cdpr_reconfig::problem::tension_method;
use cdpr_scene::SceneFile;
use cdpr_tension::Policy;
use cdpr_tension::TensionProblem;
use nalgebra::Vector3;
use serde_json::{Value, json};

/// Samples are at most this far apart along the path, m …
pub const SPACING: f64 = 0.01;
/// … unless the path would need more than this many; then they are spread evenly.
pub const MAX_SAMPLES: usize = 1500;

/// The scene's settings the page uses: the clearances and the tension policy.
#[derive(Debug, Clone, Copy)]
pub struct Settings {
    /// Least cable–obstacle distance, m (`reconfig.d_min`).
    pub d_min: f64,
    /// The planner's band's lower limit, m (`planner.band[0]`).
    pub x_lower: f64,
    /// How tensions are chosen (`reconfig.tension_policy`), as `cdpr run` chooses them.
    pub policy: Policy,
}

impl Settings {
    /// The settings of `scene` (its defaults where it has none).
    pub fn of(doc: &SceneFile) -> Self {
        let clearances = doc.clearances();
        Self {
            d_min: clearances.cable,
            x_lower: clearances.platform,
            policy: doc.reconfig_settings().tension_policy,
        }
    }
}

/// One step of the slider.
#[derive(Debug, Clone)]
pub struct Sample {
    /// Arc length from the start over the path's length, in [0, 1].
    pub s: f64,
    /// The path point at or before the sample.
    pub point: usize,
    /// The platform's pose.
    pub pose: Pose,
    /// Index into [`Timeline::anchor_sets`].
    pub anchor_set: usize,
}

/// Where the anchors moved: before leaving `point`, to `anchor_set`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Reconfiguration {
    /// The path point.
    pub point: usize,
    /// Index into [`Timeline::anchor_sets`].
    pub anchor_set: usize,
}

/// The slider's samples, the path points they come from and the anchor sets in use.
#[derive(Debug, Clone)]
pub struct Timeline {
    /// The path's points (a run's discretised points, a plan's waypoints); empty for a
    /// single pose.
    pub path_points: Vec<Pose>,
    /// The scene's anchors first, then one set per reconfiguration.
    pub anchor_sets: Vec<Vec<Vector3<f64>>>,
    /// In path order.
    pub reconfigurations: Vec<Reconfiguration>,
    /// At least one.
    pub samples: Vec<Sample>,
}

fn lerp(a: &Pose, b: &Pose, t: f64) -> Pose {
    Pose::new(
        a.position + (b.position - a.position) * t,
        a.euler + (b.euler - a.euler) * t,
    )
}

/// Samples along `points` (piece `k` with anchor set `sets[k]`), at most [`SPACING`]
/// apart (or [`MAX_SAMPLES`] in all), ending exactly at the last point.
fn sample(points: &[Pose], sets: &[usize]) -> Vec<Sample> {
    let lengths: Vec<f64> = points
        .windows(2)
        .map(|w| (w[1].position - w[0].position).norm())
        .collect();
    let total: f64 = lengths.iter().sum();
    let h = SPACING.max(total / MAX_SAMPLES as f64);
    let mut samples = Vec::new();
    let mut done = 0.0;
    for (k, w) in points.windows(2).enumerate() {
        let n = ((lengths[k] / h).ceil() as usize).max(1);
        for j in 0..n {
            let t = j as f64 / n as f64;
            samples.push(Sample {
                s: if total > 0.0 {
                    (done + t * lengths[k]) / total
                } else {
                    0.0
                },
                point: k,
                pose: lerp(&w[0], &w[1], t),
                anchor_set: sets[k],
            });
        }
        done += lengths[k];
    }
    if let Some(last) = points.last() {
        samples.push(Sample {
            s: 1.0,
            point: points.len() - 1,
            pose: *last,
            anchor_set: sets.last().copied().unwrap_or(0),
        });
    }
    samples
}

fn anchors_of(robot: &Robot) -> Vec<Vector3<f64>> {
    robot.anchors()
}

impl Timeline {
    /// Along a run: its points, its anchors per segment and where they moved.
    pub fn from_run(robot: &Robot, run: &Run) -> Self {
        let mut anchor_sets = vec![anchors_of(robot)];
        let mut reconfigurations = Vec::new();
        let mut sets = Vec::with_capacity(run.segments.len());
        for (k, s) in run.segments.iter().enumerate() {
            if s.reconfigured {
                anchor_sets.push(s.anchors.clone());
                reconfigurations.push(Reconfiguration {
                    point: k,
                    anchor_set: anchor_sets.len() - 1,
                });
            }
            sets.push(anchor_sets.len() - 1);
        }
        Self {
            samples: sample(&run.points, &sets),
            path_points: run.points.clone(),
            anchor_sets,
            reconfigurations,
        }
    }

    /// Along a plan's path at the task's orientation, with the scene's anchors.
    pub fn from_path(scene: &Scene, path: &[Vector3<f64>]) -> Self {
        let euler = scene
            .task
            .as_ref()
            .map_or_else(Vector3::zeros, |t| t.euler_deg.map(f64::to_radians));
        let points: Vec<Pose> = path.iter().map(|p| Pose::new(*p, euler)).collect();
        Self {
            samples: sample(&points, &vec![0; points.len().saturating_sub(1)]),
            path_points: points,
            anchor_sets: vec![anchors_of(&scene.robot)],
            reconfigurations: Vec::new(),
        }
    }

    /// One pose (the scene's default, else the workspace's centre, else the anchors'
    /// centroid) and no path.
    pub fn at_pose(scene: &Scene) -> Self {
        let anchors = anchors_of(&scene.robot);
        let pose = scene.default_pose().unwrap_or_else(|| {
            let centre = scene.workspace.as_ref().map_or_else(
                || anchors.iter().sum::<Vector3<f64>>() / anchors.len().max(1) as f64,
                |w| w.center(),
            );
            Pose::from_position(centre)
        });
        Self {
            path_points: Vec::new(),
            anchor_sets: vec![anchors],
            reconfigurations: Vec::new(),
            samples: vec![Sample {
                s: 0.0,
                point: 0,
                pose,
                anchor_set: 0,
            }],
        }
    }

    /// cdpr's numbers at every sample, as the page's `timeline` object (one array per
    /// quantity, one entry per sample), and the range of the feasible tensions over all
    /// samples (N).
    pub fn evaluate(
        &self,
        scene: &Scene,
        collider: &Collider,
        settings: &Settings,
    ) -> (Value, Option<[f64; 2]>) {
        let robots: Vec<Robot> = self
            .anchor_sets
            .iter()
            .map(|set| scene.robot.with_anchors(set).unwrap_or(scene.robot.clone()))
            .collect();
        let policy = settings.policy;
        let method = tension_method(policy, scene.robot.redundancy());
        let mut range: Option<[f64; 2]> = None;
        let mut c = Columns::default();
        for sample in &self.samples {
            let robot = &robots[sample.anchor_set];
            let pose = &sample.pose;
            let rotation = pose.rotation();
            // The cable model's span ends: where each cable leaves the frame and where it
            // meets the platform.
            let (exits, attachments): (Vec<[f64; 3]>, Vec<[f64; 3]>) = robot
                .cables
                .iter()
                .map(|cable| {
                    let (e, b) = cable.span(&pose.position, &rotation).ends();
                    (<[f64; 3]>::from(e), <[f64; 3]>::from(b))
                })
                .unzip();
            let tensions = TensionProblem::at_pose(robot, pose, &scene.load)
                .and_then(|p| p.distribute(method, Some(policy)))
                .ok()
                .filter(|d| d.feasible)
                .and_then(|d| d.tensions)
                .map(|t| t.as_slice().to_vec());
            for &t in tensions.iter().flatten() {
                let r = range.get_or_insert([t, t]);
                r[0] = r[0].min(t);
                r[1] = r[1].max(t);
            }
            let nearest = collider
                .cables(robot, pose)
                .unwrap_or_else(|_| vec![None; robot.cable_count()]);
            let clearance: Vec<Option<f64>> =
                nearest.iter().map(|n| n.map(|n| n.distance())).collect();
            c.too_close.push(json!(
                clearance
                    .iter()
                    .map(|d| d.is_some_and(|d| d < settings.d_min))
                    .collect::<Vec<_>>()
            ));
            c.cable_obstacle.push(json!(
                nearest
                    .iter()
                    .map(|n| n.map(|n| n.obstacle))
                    .collect::<Vec<_>>()
            ));
            c.cable_clearance.push(json!(clearance));
            let platform = collider.platform(pose).ok().flatten();
            c.platform_clearance
                .push(json!(platform.map(|n| n.distance())));
            c.platform_obstacle
                .push(json!(platform.map(|n| n.obstacle)));
            c.s.push(json!(sample.s));
            c.point.push(json!(sample.point));
            c.position.push(json!(pose.position.as_slice()));
            c.euler.push(json!(pose.euler.as_slice()));
            // Row-major: nalgebra stores columns, so the transpose's storage is the rows.
            c.rotation.push(json!(rotation.transpose().as_slice()));
            c.anchor_set.push(json!(sample.anchor_set));
            c.exits.push(json!(exits));
            c.attachments.push(json!(attachments));
            c.tensions.push(json!(tensions));
        }
        (serde_json::to_value(c).unwrap_or(Value::Null), range)
    }
}

/// The page's `timeline`: one array per quantity, one entry per sample.
#[derive(Debug, Default, serde::Serialize)]
struct Columns {
    /// Arc length over the path's length.
    s: Vec<Value>,
    /// The path point at or before the sample.
    point: Vec<Value>,
    /// The platform's position, m.
    position: Vec<Value>,
    /// Its Euler angles (α, β, γ), rad.
    euler: Vec<Value>,
    /// Its rotation `R = Rz(γ)·Ry(β)·Rx(α)`, nine numbers row by row.
    rotation: Vec<Value>,
    /// The anchor set in use.
    anchor_set: Vec<Value>,
    /// Each cable's exit point in the world (where it leaves the frame: its anchor), m.
    exits: Vec<Value>,
    /// Each cable's attachment point in the world, m.
    attachments: Vec<Value>,
    /// The tensions as `cdpr run` chooses them (N), or null where none are feasible.
    tensions: Vec<Value>,
    /// Each cable's distance to the nearest obstacle, m (null without obstacles).
    cable_clearance: Vec<Value>,
    /// That obstacle's index in the scene file.
    cable_obstacle: Vec<Value>,
    /// Each cable closer than D_min to an obstacle.
    too_close: Vec<Value>,
    /// The platform's distance to the nearest obstacle, m.
    platform_clearance: Vec<Value>,
    /// That obstacle's index.
    platform_obstacle: Vec<Value>,
}
