//! Loading and saving layer programs: JSON or YAML, format and version checked first.
//!
//! The header (`format`, `version`) is read from a generic value before the full,
//! strict deserialisation, so a program of another version is reported as such and
//! not as an unknown field of this version's schema.

use crate::program::{Program, ProgramError, PROGRAM_FORMAT, PROGRAM_VERSION};

impl Program {
    /// Parses, checks and validates a program written as JSON.
    pub fn from_json(text: &str) -> Result<Program, ProgramError> {
        crate::input::check_nesting(text, crate::input::MAX_NESTING).map_err(ProgramError::Syntax)?;
        let value: serde_json::Value = serde_json::from_str(text).map_err(|e| ProgramError::Syntax(e.to_string()))?;
        check_header(
            value.get("format").and_then(|v| v.as_str()),
            value.get("version").map(json_version),
        )?;
        let program: Program = serde_json::from_value(value).map_err(|e| ProgramError::Syntax(e.to_string()))?;
        program.validate()?;
        Ok(program)
    }

    /// Parses, checks and validates a program written as YAML.
    pub fn from_yaml(text: &str) -> Result<Program, ProgramError> {
        crate::input::check_nesting(text, crate::input::MAX_NESTING).map_err(ProgramError::Syntax)?;
        let value: serde_yaml::Value = serde_yaml::from_str(text).map_err(|e| ProgramError::Syntax(e.to_string()))?;
        check_header(
            value.get("format").and_then(|v| v.as_str()),
            value.get("version").map(yaml_version),
        )?;
        let program: Program = serde_yaml::from_value(value).map_err(|e| ProgramError::Syntax(e.to_string()))?;
        program.validate()?;
        Ok(program)
    }

    /// Parses a program as JSON when its first non-blank character is `{`, else as YAML.
    pub fn from_str_auto(text: &str) -> Result<Program, ProgramError> {
        if text.trim_start().starts_with('{') {
            Self::from_json(text)
        } else {
            Self::from_yaml(text)
        }
    }

    /// Returns the program as pretty-printed JSON (no trailing newline).
    pub fn to_json_pretty(&self) -> Result<String, ProgramError> {
        serde_json::to_string_pretty(self).map_err(|e| ProgramError::Syntax(e.to_string()))
    }

    /// Returns the program as YAML.
    pub fn to_yaml(&self) -> Result<String, ProgramError> {
        serde_yaml::to_string(self).map_err(|e| ProgramError::Syntax(e.to_string()))
    }
}

/// A version field read leniently: a number, or something that is not one.
enum VersionField {
    Number(u64),
    NotANumber,
}

fn json_version(v: &serde_json::Value) -> VersionField {
    v.as_u64().map_or(VersionField::NotANumber, VersionField::Number)
}

fn yaml_version(v: &serde_yaml::Value) -> VersionField {
    v.as_u64().map_or(VersionField::NotANumber, VersionField::Number)
}

/// Checks `format` and `version` before the schema is applied.
fn check_header(format: Option<&str>, version: Option<VersionField>) -> Result<(), ProgramError> {
    match format {
        None => return Err(ProgramError::Syntax("missing string field `format`".into())),
        Some(f) if f != PROGRAM_FORMAT => return Err(ProgramError::Format(f.to_string())),
        Some(_) => {}
    }
    match version {
        None => Err(ProgramError::Syntax("missing field `version`".into())),
        Some(VersionField::NotANumber) => Err(ProgramError::Syntax("`version` is not a whole number".into())),
        Some(VersionField::Number(v)) if v == u64::from(PROGRAM_VERSION) => Ok(()),
        Some(VersionField::Number(v)) => Err(ProgramError::Version(u32::try_from(v).unwrap_or(u32::MAX))),
    }
}
