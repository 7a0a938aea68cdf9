//! Errors of the body module: bad shapes, bad body parameters and bad
//! measurement files. Each variant names what was wrong, the value and what
//! is allowed (the later CLI maps every variant to exit status 2).

use thiserror::Error;

use crate::fmt::{echo, num};

/// Why a body or a shape could not be built.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum BodyError {
    /// A joint angle of a named shape is outside the human range
    /// ([`crate::body::JointRanges`]) or not finite.
    #[error("shape `{shape}`: {angle} = {} rad is outside the allowed range [{}, {}] rad", num(*value_rad), num(*min_rad), num(*max_rad))]
    ShapeOutOfRange {
        /// The shape's name as the caller gave it.
        shape: String,
        /// `hip_flexion_rad`, `knee_flexion_rad` or `shoulder_flexion_rad`.
        angle: &'static str,
        /// The offending value (rad).
        value_rad: f64,
        /// Smallest allowed value (rad).
        min_rad: f64,
        /// Largest allowed value (rad).
        max_rad: f64,
    },
    /// A body parameter (`mass_kg`, `height_m`) is not finite or out of range.
    #[error("{key} = {} is not allowed: expected a finite number in ({}, {})", num(*value), num(*min), num(*max))]
    Parameter {
        /// The parameter's name, unit included.
        key: &'static str,
        /// The offending value.
        value: f64,
        /// Exclusive lower bound.
        min: f64,
        /// Exclusive upper bound.
        max: f64,
    },
    /// The measurement file could not be read.
    #[error("{}: cannot read the measurement file: {reason}", echo(file))]
    Read {
        /// The file as the caller named it.
        file: String,
        /// The operating system's message.
        reason: String,
    },
    /// A line that is neither a comment nor `key: value`.
    #[error(
        "{}: line {line}: expected `key: value`, found `{}`",
        echo(file),
        echo(text)
    )]
    Syntax {
        /// The file label.
        file: String,
        /// 1-based line number.
        line: usize,
        /// The line as written.
        text: String,
    },
    /// A key that is not one of Yeadon's 95 measurements,
    /// `measurementconversionfactor` or `totalmass`.
    #[error("{}: line {line}: unknown key `{}`: allowed are measurementconversionfactor, totalmass and Yeadon's 95 measurement names (Ls1L … Lk6d)", echo(file), echo(key))]
    UnknownKey {
        /// The file label.
        file: String,
        /// 1-based line number.
        line: usize,
        /// The key as written.
        key: String,
    },
    /// A key given twice.
    #[error("{}: line {line}: key `{}` given a second time", echo(file), echo(key))]
    DuplicateKey {
        /// The file label.
        file: String,
        /// 1-based line number of the second occurrence.
        line: usize,
        /// The key.
        key: String,
    },
    /// A required key is absent.
    #[error("{}: missing key `{key}`: {allowed}", echo(file))]
    MissingKey {
        /// The file label.
        file: String,
        /// The missing key.
        key: String,
        /// What is expected there.
        allowed: &'static str,
    },
    /// A value that is not a number.
    #[error(
        "{}: line {line}: `{}` = `{}` is not a number",
        echo(file),
        echo(key),
        echo(value)
    )]
    NotANumber {
        /// The file label.
        file: String,
        /// 1-based line number.
        line: usize,
        /// The key.
        key: String,
        /// The value as written.
        value: String,
    },
    /// A number outside what the key allows (a measurement must be a finite
    /// positive length, the conversion factor finite and positive).
    #[error("{}: `{}` = {}: expected {allowed}", echo(file), echo(key), num(*value))]
    BadValue {
        /// The file label.
        file: String,
        /// The key.
        key: String,
        /// The value as written (converted units where it says so).
        value: f64,
        /// What is allowed.
        allowed: &'static str,
    },
    /// Measurements that are each valid but do not make a body: a level
    /// length not beyond the previous one, or a stadium the model cannot
    /// correct.
    #[error("{}: `{}` = {} m: {reason}", echo(file), echo(key), num(*value))]
    Geometry {
        /// The file label.
        file: String,
        /// The key at fault.
        key: String,
        /// Its value in metres (after the conversion factor).
        value: f64,
        /// What is wrong and what is allowed.
        reason: String,
    },
}
