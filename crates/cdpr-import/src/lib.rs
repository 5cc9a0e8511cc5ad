//! # cdpr-import
//!
//! Robots from other tools' model files, as cdpr scenes ([`cdpr_model::Scene`]).
//!
//! - [`caspr`]: CASPR's XML model files (bodies, cables, trajectories) of single-link
//!   robots: spatial (`SPATIAL_EULER_XYZ`), translational (`T_XYZ`) and planar
//!   (`PLANAR_XY`, `PLANAR_YZ`, `PLANAR_XZ`) joints with ideal cables.
//!
//! Errors ([`ImportError`]) name the file, line and column and the XML element at fault;
//! what cdpr cannot model is refused, never approximated. Values cdpr needs that the
//! files do not give are filled with documented defaults, each with a warning.
//!
//! Units are SI, angles in radians (degrees only in the scene's `_deg` fields).
//!
//! # Example
//! ```
//! use cdpr_import::caspr::{import, ImportOptions};
//! let err = import("<bodies_system><links>", "<cables/>", &ImportOptions::default()).unwrap_err();
//! assert!(err.to_string().starts_with("bodies XML:1:"), "{err}");
//! assert!(err.to_string().contains("truncated"), "{err}");
//! ```
#![warn(missing_docs)]

pub mod caspr;
pub mod error;

pub use error::{ImportError, Input, Place};
