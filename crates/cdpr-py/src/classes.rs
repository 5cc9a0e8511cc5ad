//! `cdpr.Scene` (a scene file: robot, load, obstacles, task, settings) and `cdpr.Robot`
//! (cables, platform, motion pattern), both immutable, both picklable (as their JSON), so
//! that Dask and multiprocessing can ship them to workers.

use crate::convert::{self, matrix_out, vec_out};
use crate::core::{self, RobotParts};
use crate::errors::OrRaise;
use numpy::{PyArray1, PyArray2};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyTuple};
use std::path::PathBuf;

/// A scene: a robot, its load, obstacles, workspace, task, named poses and the planner's
/// and reconfiguration's settings (docs/scene-format.md). Units: m, rad, N, N·m, kg.
#[pyclass(frozen, module = "cdpr")]
#[derive(Debug, Clone)]
pub struct Scene {
    /// The scene.
    pub scene: core::SceneFile,
}

/// A robot: cables (anchors, attachments, tension bounds, E·A), platform (mass, centre of
/// mass, box) and motion pattern. Units: m, N, kg.
#[pyclass(frozen, module = "cdpr")]
#[derive(Debug, Clone)]
pub struct Robot {
    /// The robot.
    pub robot: core::Robot,
}

/// `E·A` of a cable built from arrays without `ea`, N (only the cable stiffness `K₂`
/// uses it).
pub const DEFAULT_EA: f64 = 1e5;

fn three(obj: Option<&Bound<'_, PyAny>>, what: &str, default: [f64; 3]) -> PyResult<[f64; 3]> {
    match obj {
        None => Ok(default),
        Some(o) => {
            let v = convert::vector(o, what, Some(3))?;
            Ok([v[0], v[1], v[2]])
        }
    }
}

fn reduce<'py>(obj: &Bound<'py, PyAny>, json: String) -> PyResult<Bound<'py, PyTuple>> {
    let ctor = obj.get_type().getattr("from_json")?;
    PyTuple::new(
        obj.py(),
        [ctor.into_any(), PyTuple::new(obj.py(), [json])?.into_any()],
    )
}

#[pymethods]
impl Scene {
    /// Reads, parses and validates a scene file (JSON). Raises BadInput with the file and
    /// the JSON path at fault, as the CLI prints it.
    #[staticmethod]
    fn load(py: Python<'_>, path: PathBuf) -> PyResult<Self> {
        let scene = core::load_scene(&path).or_raise(py)?;
        Ok(Self { scene })
    }

    /// Parses and validates a scene from JSON text.
    #[staticmethod]
    fn from_json(py: Python<'_>, text: &str) -> PyResult<Self> {
        let scene = core::scene_from_json(text).or_raise(py)?;
        Ok(Self { scene })
    }

    /// A scene holding only `robot`, with an optional load: `force` (N) and `moment`
    /// (N·m) in the world frame, besides gravity.
    #[staticmethod]
    #[pyo3(signature = (robot, force=None, moment=None))]
    fn from_robot(
        py: Python<'_>,
        robot: &Robot,
        force: Option<&Bound<'_, PyAny>>,
        moment: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<Self> {
        let f = three(force, "force", [0.0; 3])?;
        let m = three(moment, "moment", [0.0; 3])?;
        let scene = core::scene_of_robot(&robot.robot, f, m).or_raise(py)?;
        Ok(Self { scene })
    }

    /// The scene as the scene file's JSON (parses back to an equal scene).
    fn to_json(&self) -> String {
        core::scene_to_json(&self.scene)
    }

    /// The robot.
    #[getter]
    fn robot(&self) -> Robot {
        Robot {
            robot: self.scene.scene.robot.clone(),
        }
    }

    /// A copy of this scene with another robot (validated with the rest of the scene).
    fn with_robot(&self, py: Python<'_>, robot: &Robot) -> PyResult<Self> {
        let scene = core::scene_with_robot(&self.scene, &robot.robot).or_raise(py)?;
        Ok(Self { scene })
    }

    /// The pose the CLI uses without `--pose` (the first named pose, else the task's
    /// start) as `[x, y, z, roll, pitch, yaw]` (m, rad), or None.
    #[getter]
    fn default_pose<'py>(&self, py: Python<'py>) -> Option<Bound<'py, PyArray1<f64>>> {
        core::default_pose(&self.scene).map(|p| vec_out(py, p.to_array().to_vec()))
    }

    /// The external wrench `w` at `pose` from gravity and the scene's load (N, N·m;
    /// equilibrium `J·t + w = 0`), `n` entries.
    fn external_wrench<'py>(
        &self,
        py: Python<'py>,
        pose: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let p = convert::pose(pose, "pose")?;
        Ok(vec_out(py, core::scene_wrench(&self.scene, &p)))
    }

    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<Bound<'py, PyTuple>> {
        reduce(slf.as_any(), slf.get().to_json())
    }

    fn __repr__(&self) -> String {
        core::scene_repr(&self.scene)
    }
}

impl Robot {
    fn parts(&self) -> RobotParts {
        core::robot_parts(&self.robot)
    }
}

#[pymethods]
impl Robot {
    /// A robot from arrays: `anchors` and `attachments` (m × 3, m; anchors in the world
    /// frame, attachments in the platform frame), `mass` (kg), tension bounds `t_min`,
    /// `t_max` (N; one number or one per cable), `ea` (E·A, N; one or per cable; default
    /// 1e5; only the cable stiffness K₂ uses it), `motion` (`spatial6`, `translational3`,
    /// `planar3`), `com`, `box` and `box_center` (m; the box's side lengths and its centre
    /// in the platform frame), `gravity` (m/s²). Validated as a scene file's robot.
    #[new]
    #[pyo3(signature = (anchors, attachments, *, mass, t_min, t_max, ea=None, motion="spatial6", com=None, r#box=None, box_center=None, gravity=None, name="robot"))]
    #[allow(clippy::too_many_arguments)]
    fn new(
        py: Python<'_>,
        anchors: &Bound<'_, PyAny>,
        attachments: &Bound<'_, PyAny>,
        mass: f64,
        t_min: &Bound<'_, PyAny>,
        t_max: &Bound<'_, PyAny>,
        ea: Option<&Bound<'_, PyAny>>,
        motion: &str,
        com: Option<&Bound<'_, PyAny>>,
        r#box: Option<&Bound<'_, PyAny>>,
        box_center: Option<&Bound<'_, PyAny>>,
        gravity: Option<&Bound<'_, PyAny>>,
        name: &str,
    ) -> PyResult<Self> {
        let anchors = convert::points(anchors, "anchors")?;
        let m = anchors.len();
        let parts = RobotParts {
            name: name.to_owned(),
            motion: motion.to_owned(),
            attachments: convert::points(attachments, "attachments")?,
            t_min: convert::per_cable(t_min, "t_min", m)?,
            t_max: convert::per_cable(t_max, "t_max", m)?,
            ea: match ea {
                Some(ea) => convert::per_cable(ea, "ea", m)?,
                None => vec![DEFAULT_EA; m],
            },
            mass,
            com: three(com, "com", [0.0; 3])?,
            box_size: r#box.map(|b| three(Some(b), "box", [0.0; 3])).transpose()?,
            box_center: three(box_center, "box_center", [0.0; 3])?,
            gravity: three(gravity, "gravity", [0.0, 0.0, -9.81])?,
            anchors,
        };
        let robot = core::robot_from_parts(&parts).or_raise(py)?;
        Ok(Self { robot })
    }

    /// Parses and validates a robot from the JSON of a scene file's `robot` section.
    #[staticmethod]
    fn from_json(py: Python<'_>, text: &str) -> PyResult<Self> {
        let robot = core::robot_from_json(text).or_raise(py)?;
        Ok(Self { robot })
    }

    /// The robot as the JSON of a scene file's `robot` section.
    fn to_json(&self) -> String {
        core::robot_to_json(&self.robot)
    }

    /// The name.
    #[getter]
    fn name(&self) -> String {
        self.parts().name
    }

    /// The motion pattern: `spatial6`, `translational3` or `planar3`.
    #[getter]
    fn motion(&self) -> String {
        self.parts().motion
    }

    /// Degrees of freedom `n` (6 or 3).
    #[getter]
    fn dof(&self) -> usize {
        core::robot_dof(&self.robot)
    }

    /// Number of cables `m`.
    #[getter]
    fn cable_count(&self) -> usize {
        core::cable_count(&self.robot)
    }

    /// Anchor points in the world frame, (m, 3), m.
    #[getter]
    fn anchors<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        let a = self.parts().anchors;
        convert::rows_out(py, a.concat(), 3)
    }

    /// Attachment points in the platform frame, (m, 3), m.
    #[getter]
    fn attachments<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        let a = self.parts().attachments;
        convert::rows_out(py, a.concat(), 3)
    }

    /// Lower tension bounds, (m,), N.
    #[getter]
    fn t_min<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        vec_out(py, self.parts().t_min)
    }

    /// Upper tension bounds, (m,), N.
    #[getter]
    fn t_max<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        vec_out(py, self.parts().t_max)
    }

    /// Axial stiffness E·A of each cable, (m,), N.
    #[getter]
    fn ea<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        vec_out(py, self.parts().ea)
    }

    /// Platform mass, kg.
    #[getter]
    fn mass(&self) -> f64 {
        self.parts().mass
    }

    /// The platform's inertia tensor about its centre of mass, platform frame, (3, 3),
    /// kg·m²: the scene's `robot.platform.inertia`, or its documented default (the solid
    /// box's; zero without a box). Read-only.
    #[getter]
    fn inertia<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        convert::rows_out(py, core::platform_inertia(&self.robot).concat(), 3)
    }

    /// A copy with the anchors moved: (m, 3), m, in the world frame.
    fn with_anchors(&self, py: Python<'_>, anchors: &Bound<'_, PyAny>) -> PyResult<Self> {
        let a = convert::points(anchors, "anchors")?;
        let robot = core::robot_with_anchors(&self.robot, &a).or_raise(py)?;
        Ok(Self { robot })
    }

    /// The wrench matrix `J` at `pose` (`n × m`; rows force then moment, N per N of
    /// tension and N·m per N), with equilibrium `J·t + w = 0`.
    fn wrench_matrix<'py>(
        &self,
        py: Python<'py>,
        pose: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let p = convert::pose(pose, "pose")?;
        let j = core::wrench_matrix(&self.robot, &p).or_raise(py)?;
        Ok(matrix_out(py, &j))
    }

    /// The cable lengths at `pose`, (m,), m.
    fn lengths<'py>(
        &self,
        py: Python<'py>,
        pose: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let p = convert::pose(pose, "pose")?;
        Ok(vec_out(py, core::lengths(&self.robot, &p).or_raise(py)?))
    }

    /// The external wrench at `pose` from gravity and a load `force` (N) and `moment`
    /// (N·m), `n` entries.
    #[pyo3(signature = (pose, force=None, moment=None))]
    fn external_wrench<'py>(
        &self,
        py: Python<'py>,
        pose: &Bound<'py, PyAny>,
        force: Option<&Bound<'py, PyAny>>,
        moment: Option<&Bound<'py, PyAny>>,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let p = convert::pose(pose, "pose")?;
        let (f, m) = (
            three(force, "force", [0.0; 3])?,
            three(moment, "moment", [0.0; 3])?,
        );
        Ok(vec_out(py, core::external_wrench(&self.robot, &p, f, m)))
    }

    /// The stiffness at `pose` under `tensions` (N, one per cable, ≥ 0), in twist
    /// coordinates: a dict of `k1`, `k2`, `k` (n × n; N/m, N, N·m/rad blocks), `k_euler`
    /// (K in Euler-angle coordinates) and `frobenius`, `spectral`, `min_eigenvalue`.
    /// `unstretched`: the cable spring constant uses l₀ = l·EA/(EA + t), not l.
    #[pyo3(signature = (pose, tensions, unstretched=false))]
    fn stiffness<'py>(
        &self,
        py: Python<'py>,
        pose: &Bound<'py, PyAny>,
        tensions: &Bound<'py, PyAny>,
        unstretched: bool,
    ) -> PyResult<Bound<'py, PyDict>> {
        let p = convert::pose(pose, "pose")?;
        let t = convert::vector(tensions, "tensions", None)?;
        let k = core::stiffness(&self.robot, &p, &t, unstretched).or_raise(py)?;
        let d = PyDict::new(py);
        d.set_item("k1", matrix_out(py, &k.k1))?;
        d.set_item("k2", matrix_out(py, &k.k2))?;
        d.set_item("k", matrix_out(py, &k.k))?;
        d.set_item("k_euler", matrix_out(py, &k.k_euler))?;
        for (name, v) in ["frobenius", "spectral", "min_eigenvalue"]
            .iter()
            .zip(k.measures)
        {
            d.set_item(name, v)?;
        }
        Ok(d)
    }

    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<Bound<'py, PyTuple>> {
        reduce(slf.as_any(), slf.get().to_json())
    }

    fn __repr__(&self) -> String {
        let p = self.parts();
        format!(
            "cdpr.Robot(name={:?}, cables={}, motion={})",
            p.name,
            p.anchors.len(),
            p.motion
        )
    }
}
