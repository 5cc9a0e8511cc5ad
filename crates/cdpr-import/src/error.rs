//! The one error type of this crate, and where in an input file a problem is.

use cdpr_model::SceneError;
use std::fmt;
use std::path::PathBuf;

/// Which input a [`Place`] is in.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum Input {
    /// The bodies file (`*_bodies.xml`): links, joint, mass, centre of mass.
    Bodies,
    /// The cables file (`*_cables.xml`): cable sets, force limits, attachments.
    Cables,
    /// The trajectories file (`*_trajectories.xml`).
    Trajectories,
}

impl Input {
    /// The input's name in messages when no file path is known (`bodies XML`).
    pub fn name(self) -> &'static str {
        match self {
            Self::Bodies => "bodies XML",
            Self::Cables => "cables XML",
            Self::Trajectories => "trajectories XML",
        }
    }
}

/// A position in an input: the file (its path when read from disk), line and column, both
/// counted from 1. Displayed as `FILE:LINE:COLUMN`, the form editors jump to.
///
/// # Example
/// ```
/// use cdpr_import::{Input, Place};
/// let place = Place { input: Input::Cables, file: None, line: 12, column: 9 };
/// assert_eq!(place.to_string(), "cables XML:12:9");
/// ```
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Place {
    /// Which input.
    pub input: Input,
    /// The file's path, when the input was read from a file.
    pub file: Option<PathBuf>,
    /// Line, from 1.
    pub line: u32,
    /// Column (in characters), from 1.
    pub column: u32,
}

impl fmt::Display for Place {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match &self.file {
            Some(file) => write!(f, "{}:{}:{}", file.display(), self.line, self.column),
            None => write!(f, "{}:{}:{}", self.input.name(), self.line, self.column),
        }
    }
}

/// Why a model could not be imported.
///
/// Every variant but [`ImportError::Io`] and [`ImportError::Option`] names the place in
/// the input ([`ImportError::place`]) and, where there is one, the XML element at fault.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum ImportError {
    /// A file could not be read.
    #[error("cannot read {}", file.display())]
    Io {
        /// The file.
        file: PathBuf,
        /// The underlying error.
        source: std::io::Error,
    },
    /// The text is not well-formed XML (truncated, unclosed or mismatched tags, ...).
    #[error("{place}: malformed XML: {message}")]
    Malformed {
        /// Where the parser stopped.
        place: Place,
        /// The parser's message.
        message: String,
    },
    /// An element or attribute is missing, or its value is wrong (a count of numbers, a
    /// number, an unknown name, a reference to something that does not exist).
    #[error("{place}: <{element}>: {message}")]
    Invalid {
        /// Where the element (or attribute) starts.
        place: Place,
        /// The element's tag name.
        element: String,
        /// What is wrong.
        message: String,
    },
    /// The model uses a feature cdpr does not model (several links, spring or
    /// variable-stiffness cables, pulleys with a `cable_entry_vector`, spherical joints):
    /// importing it would give a wrong robot.
    #[error("{place}: <{element}>: not supported: {reason}")]
    Unsupported {
        /// Where the element starts.
        place: Place,
        /// The element's tag name.
        element: String,
        /// What cdpr cannot represent, and what it supports instead.
        reason: String,
    },
    /// An import option is invalid (`ea`, `platform_box`).
    #[error("option `{name}`: {message}")]
    Option {
        /// The option's name.
        name: &'static str,
        /// What is wrong.
        message: String,
    },
    /// The imported robot fails cdpr's validation at a pose the model names (a cable of
    /// zero length at `q_initial` or at a trajectory point).
    #[error("{place}: {source}")]
    Scene {
        /// The element that gave the pose (or the robot).
        place: Place,
        /// The scene loader's error.
        source: SceneError,
    },
}

impl ImportError {
    /// The place in the input the error is about, when there is one.
    pub fn place(&self) -> Option<&Place> {
        match self {
            Self::Malformed { place, .. }
            | Self::Invalid { place, .. }
            | Self::Unsupported { place, .. }
            | Self::Scene { place, .. } => Some(place),
            Self::Io { .. } | Self::Option { .. } => None,
        }
    }

    /// The error with `file` recorded as the path of `input`, so that messages name it.
    pub(crate) fn in_file(mut self, input: Input, file: &std::path::Path) -> Self {
        if let Self::Malformed { place, .. }
        | Self::Invalid { place, .. }
        | Self::Unsupported { place, .. }
        | Self::Scene { place, .. } = &mut self
        {
            if place.input == input {
                place.file = Some(file.to_owned());
            }
        }
        self
    }
}
