//! Error values: every message carries the file, line and column it is about.

use crate::plan::Location;
use std::fmt;
use std::path::Path;

/// One problem found in a graph, parameter or profile file.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("{}:{}:{}: {message}", location.file.display(), location.line, location.column)]
pub struct GraphError {
    /// Where the problem is.
    pub location: Location,
    /// What is wrong and what was expected.
    pub message: String,
}

impl GraphError {
    /// An error at `file:line:column`.
    pub fn new(file: &Path, (line, column): (u32, u32), message: impl Into<String>) -> Self {
        GraphError {
            location: Location {
                file: file.to_path_buf(),
                line,
                column,
            },
            message: message.into(),
        }
    }

    /// An error at a known location.
    pub fn at(location: &Location, message: impl Into<String>) -> Self {
        GraphError {
            location: location.clone(),
            message: message.into(),
        }
    }
}

/// Every error found, in the order they were found; never empty when returned as `Err`.
#[derive(Debug, Clone, PartialEq, Eq, Default, thiserror::Error)]
pub struct Errors(pub Vec<GraphError>);

impl fmt::Display for Errors {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        for (i, e) in self.0.iter().enumerate() {
            if i > 0 {
                writeln!(f)?;
            }
            write!(f, "{e}")?;
        }
        Ok(())
    }
}

impl From<GraphError> for Errors {
    fn from(e: GraphError) -> Self {
        Errors(vec![e])
    }
}

impl Errors {
    /// Adds one error.
    pub fn push(&mut self, e: GraphError) {
        self.0.push(e);
    }

    /// Adds several errors.
    pub fn extend(&mut self, errors: impl IntoIterator<Item = GraphError>) {
        self.0.extend(errors);
    }

    /// Whether nothing was reported.
    pub fn is_empty(&self) -> bool {
        self.0.is_empty()
    }

    /// The errors as a slice.
    pub fn list(&self) -> &[GraphError] {
        &self.0
    }

    /// `Ok(value)` when no error was collected, otherwise every collected error.
    pub fn into_result<T>(self, value: T) -> Result<T, Errors> {
        if self.0.is_empty() {
            Ok(value)
        } else {
            Err(self)
        }
    }
}
