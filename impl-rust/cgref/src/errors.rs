//! The closed list of error codes (spec/numerics.md#errors).

use std::fmt;

/// An error code the spec defines; the wire carries [`ErrorCode::as_str`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum ErrorCode {
    /// Missing or mistyped argument, non-finite where finite is required, inverted
    /// window, unknown enum value.
    InvalidArgument,
    /// Outside int32 where the lecture casts to int, or a pinned intermediate overflows.
    OutOfRange,
    /// The geometry has no answer (zero-width window to map from, ...).
    Degenerate,
    /// Bad PPM data; the error carries a detail sub-code.
    Malformed,
}

impl ErrorCode {
    pub const ALL: [ErrorCode; 4] = [
        ErrorCode::InvalidArgument,
        ErrorCode::OutOfRange,
        ErrorCode::Degenerate,
        ErrorCode::Malformed,
    ];

    pub fn as_str(self) -> &'static str {
        match self {
            ErrorCode::InvalidArgument => "invalid_argument",
            ErrorCode::OutOfRange => "out_of_range",
            ErrorCode::Degenerate => "degenerate",
            ErrorCode::Malformed => "malformed",
        }
    }
}

impl fmt::Display for ErrorCode {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.as_str())
    }
}

/// An error the spec defines. `message` is for humans and never compared; `detail` is
/// the `malformed` sub-code (`bad_magic`, `truncated`, ...).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct CgError {
    pub code: ErrorCode,
    pub message: String,
    pub detail: Option<String>,
}

impl CgError {
    pub fn new(code: ErrorCode, message: impl Into<String>) -> Self {
        CgError { code, message: message.into(), detail: None }
    }

    pub fn invalid(message: impl Into<String>) -> Self {
        CgError::new(ErrorCode::InvalidArgument, message)
    }

    pub fn out_of_range(message: impl Into<String>) -> Self {
        CgError::new(ErrorCode::OutOfRange, message)
    }

    pub fn degenerate(message: impl Into<String>) -> Self {
        CgError::new(ErrorCode::Degenerate, message)
    }

    pub fn malformed(detail: impl Into<String>, message: impl Into<String>) -> Self {
        CgError { code: ErrorCode::Malformed, message: message.into(), detail: Some(detail.into()) }
    }
}

impl fmt::Display for CgError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}: {}", self.code, self.message)?;
        if let Some(detail) = &self.detail {
            write!(f, " ({detail})")?;
        }
        Ok(())
    }
}

impl std::error::Error for CgError {}

/// The result of every fallible op.
pub type Result<T> = std::result::Result<T, CgError>;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn codes_are_the_closed_list() {
        let names: Vec<_> = ErrorCode::ALL.iter().map(|c| c.as_str()).collect();
        assert_eq!(names, ["invalid_argument", "out_of_range", "degenerate", "malformed"]);
        let e = CgError::malformed("bad_magic", "not a PPM");
        assert_eq!(e.code, ErrorCode::Malformed);
        assert_eq!(e.detail.as_deref(), Some("bad_magic"));
        assert_eq!(e.to_string(), "malformed: not a PPM (bad_magic)");
    }
}
