//! Checks of single values read from a scene file, each failing with a [`ModelError`]
//! that names the field by its JSON path. The model validates its robot and world with
//! them; the layers above validate their own settings sections with them, so that every
//! message has the same form (`planner.step: must be > 0, got -1`).

use crate::error::ModelError;
use nalgebra::Vector3;

/// `value` is finite.
///
/// # Errors
/// [`ModelError::NonFinite`] naming `path`.
///
/// # Example
/// ```
/// use cdpr_model::check::check_finite;
/// assert!(check_finite("robot.platform.mass", 1.0).is_ok());
/// let e = check_finite("robot.platform.mass", f64::NAN).unwrap_err();
/// assert_eq!(e.to_string(), "robot.platform.mass: must be finite, got NaN");
/// ```
pub fn check_finite(path: &str, value: f64) -> Result<(), ModelError> {
    if value.is_finite() {
        Ok(())
    } else {
        Err(ModelError::NonFinite {
            path: path.to_owned(),
            value,
        })
    }
}

/// Every coordinate of `v` is finite; a failure names the coordinate (`path[k]`).
///
/// # Errors
/// [`ModelError::NonFinite`] naming `path[k]`.
///
/// # Example
/// ```
/// use cdpr_model::check::check_finite_vec;
/// use nalgebra::Vector3;
/// let e = check_finite_vec("task.goal", &Vector3::new(1.0, f64::INFINITY, 0.0)).unwrap_err();
/// assert_eq!(e.to_string(), "task.goal[1]: must be finite, got inf");
/// ```
pub fn check_finite_vec(path: &str, v: &Vector3<f64>) -> Result<(), ModelError> {
    for k in 0..3 {
        check_finite(&format!("{path}[{k}]"), v[k])?;
    }
    Ok(())
}

/// `value` is finite and `> 0`.
///
/// # Errors
/// [`ModelError::NonFinite`] or [`ModelError::NonPositive`] naming `path`.
///
/// # Example
/// ```
/// use cdpr_model::check::check_positive;
/// let e = check_positive("planner.step", 0.0).unwrap_err();
/// assert_eq!(e.to_string(), "planner.step: must be > 0, got 0");
/// ```
pub fn check_positive(path: &str, value: f64) -> Result<(), ModelError> {
    check_finite(path, value)?;
    if value > 0.0 {
        Ok(())
    } else {
        Err(ModelError::NonPositive {
            path: path.to_owned(),
            value,
        })
    }
}

/// `value` is finite and `≥ 0`.
///
/// # Errors
/// [`ModelError::NonFinite`], or [`ModelError::Invalid`] naming `path`.
///
/// # Example
/// ```
/// use cdpr_model::check::check_non_negative;
/// assert!(check_non_negative("reconfig.d_min", 0.0).is_ok());
/// let e = check_non_negative("reconfig.d_min", -1.0).unwrap_err();
/// assert_eq!(e.to_string(), "reconfig.d_min: must be >= 0, got -1");
/// ```
pub fn check_non_negative(path: &str, value: f64) -> Result<(), ModelError> {
    check_finite(path, value)?;
    if value >= 0.0 {
        Ok(())
    } else {
        Err(ModelError::Invalid {
            path: path.to_owned(),
            reason: format!("must be >= 0, got {value}"),
        })
    }
}

/// `value` is a share: finite and in `[0, 1]`.
///
/// # Errors
/// [`ModelError::NonFinite`], or [`ModelError::Invalid`] naming `path`.
///
/// # Example
/// ```
/// use cdpr_model::check::check_share;
/// assert!(check_share("planner.goal_bias", 1.0).is_ok());
/// let e = check_share("planner.goal_bias", 1.5).unwrap_err();
/// assert_eq!(e.to_string(), "planner.goal_bias: must be in [0, 1], got 1.5");
/// ```
pub fn check_share(path: &str, value: f64) -> Result<(), ModelError> {
    check_finite(path, value)?;
    if (0.0..=1.0).contains(&value) {
        Ok(())
    } else {
        Err(ModelError::Invalid {
            path: path.to_owned(),
            reason: format!("must be in [0, 1], got {value}"),
        })
    }
}

/// A count (particles, iterations) is at least one.
///
/// # Errors
/// [`ModelError::Invalid`] naming `path`.
///
/// # Example
/// ```
/// use cdpr_model::check::check_count;
/// assert!(check_count("reconfig.particles", 40).is_ok());
/// let e = check_count("reconfig.particles", 0).unwrap_err();
/// assert_eq!(e.to_string(), "reconfig.particles: must be >= 1");
/// ```
pub fn check_count(path: &str, count: u64) -> Result<(), ModelError> {
    if count >= 1 {
        Ok(())
    } else {
        Err(ModelError::Invalid {
            path: path.to_owned(),
            reason: "must be >= 1".into(),
        })
    }
}
