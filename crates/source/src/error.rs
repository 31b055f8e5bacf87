//! Error values: every message carries the file, line and column it is about.

use crate::location::Location;
use std::fmt;
use std::path::Path;

/// One problem found in a file, at the place it was written.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("{location}: {message}")]
pub struct Error {
    /// Where the problem is.
    pub location: Location,
    /// What is wrong and what was expected.
    pub message: String,
}

impl Error {
    /// An error at `file:line:column`.
    pub fn new(file: &Path, (line, column): (u32, u32), message: impl Into<String>) -> Self {
        Error {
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
        Error {
            location: location.clone(),
            message: message.into(),
        }
    }
}

/// Every error found, in the order they were found; never empty when returned as `Err`.
#[derive(Debug, Clone, PartialEq, Eq, Default, thiserror::Error)]
pub struct Errors(pub Vec<Error>);

/// One error a line.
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

impl From<Error> for Errors {
    fn from(e: Error) -> Self {
        Errors(vec![e])
    }
}

impl Errors {
    /// Adds one error.
    pub fn push(&mut self, e: Error) {
        self.0.push(e);
    }

    /// Adds several errors.
    pub fn extend(&mut self, errors: impl IntoIterator<Item = Error>) {
        self.0.extend(errors);
    }

    /// Whether nothing was reported.
    pub fn is_empty(&self) -> bool {
        self.0.is_empty()
    }

    /// The errors as a slice.
    pub fn list(&self) -> &[Error] {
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn errors_print_one_position_a_line() {
        let file = Path::new("s.ron");
        let mut errors = Errors::default();
        assert_eq!(errors.clone().into_result(3), Ok(3));
        errors.push(Error::new(file, (2, 5), "first"));
        errors.extend([Error::at(&Location::file_start(file), "second")]);
        assert_eq!(errors.to_string(), "s.ron:2:5: first\ns.ron:1:1: second");
        assert_eq!(errors.list().len(), 2);
        assert!(errors.into_result(()).is_err());
    }
}
