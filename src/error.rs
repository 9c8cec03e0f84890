//! The one error type a user can cause: a configuration value out of range.

use std::fmt;

/// A refused input. `field` is the dotted path of the offending value
/// (`learner.eta_q`, `world.configurations[1].panels[0].cell`), `message` says
/// what is allowed and what was given.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ConfigError {
    pub field: String,
    pub message: String,
}

impl ConfigError {
    pub fn new(field: impl Into<String>, message: impl Into<String>) -> Self {
        ConfigError { field: field.into(), message: message.into() }
    }
}

impl fmt::Display for ConfigError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.field.is_empty() {
            write!(f, "{}", self.message)
        } else {
            write!(f, "{}: {}", self.field, self.message)
        }
    }
}

impl std::error::Error for ConfigError {}

/// Checks that `value` is finite and in `[lo, hi]`.
pub(crate) fn check_range(field: &str, value: f64, lo: f64, hi: f64) -> Result<(), ConfigError> {
    if value.is_finite() && value >= lo && value <= hi {
        Ok(())
    } else {
        Err(ConfigError::new(field, format!("must be a number in [{lo}, {hi}], got {value}")))
    }
}

/// Deserialises a `T` from `de`, naming the value at fault by its path under
/// `prefix` (`prefix` alone when the whole text is at fault; the bare path when
/// `prefix` is empty). Every parser of outside JSON goes through here.
pub(crate) fn deserialize_at<'de, T, D>(prefix: &str, de: D) -> Result<T, ConfigError>
where
    T: serde::Deserialize<'de>,
    D: serde::Deserializer<'de>,
{
    serde_path_to_error::deserialize(de).map_err(|e| {
        let path = e.path().to_string();
        let field = match (path.as_str(), prefix) {
            (".", _) => prefix.to_string(),
            (_, "") => path,
            _ => format!("{prefix}.{path}"),
        };
        ConfigError::new(field, e.into_inner().to_string())
    })
}

/// Parses one JSON document of at most `max_bytes` from `text` as a `T`, as
/// [`deserialize_at`] names faults; a longer text, or text after the document
/// (`{…} junk`), is refused naming `prefix` (the whole text).
pub(crate) fn from_json_at<T: serde::de::DeserializeOwned>(
    prefix: &str,
    text: &str,
    max_bytes: usize,
) -> Result<T, ConfigError> {
    if text.len() > max_bytes {
        return Err(ConfigError::new(
            prefix,
            format!(
                "{what}is {} bytes; at most {max_bytes} are accepted",
                text.len(),
                what = if prefix.is_empty() { "the configuration " } else { "" }
            ),
        ));
    }
    let mut de = serde_json::Deserializer::from_str(text);
    let value = deserialize_at(prefix, &mut de)?;
    de.end().map_err(|e| ConfigError::new(prefix, format!("unexpected text after the JSON document ({e})")))?;
    Ok(value)
}

/// Checks that a list of `len` items has `lo` to `hi` of them; `what` names them.
pub(crate) fn check_count(field: &str, len: usize, lo: usize, hi: usize, what: &str) -> Result<(), ConfigError> {
    if (lo..=hi).contains(&len) {
        Ok(())
    } else {
        Err(ConfigError::new(field, format!("must list {lo} to {hi} {what}, got {len}")))
    }
}

/// Checks that every number in `values` is finite (loaded snapshots).
pub(crate) fn check_finite(field: &str, values: &[f64]) -> Result<(), ConfigError> {
    match values.iter().position(|v| !v.is_finite()) {
        None => Ok(()),
        Some(i) => {
            Err(ConfigError::new(format!("{field}[{i}]"), format!("must be a finite number, got {}", values[i])))
        }
    }
}

/// Checks that a loaded table has the length its configuration implies.
pub(crate) fn check_len(field: &str, len: usize, want: usize) -> Result<(), ConfigError> {
    if len == want {
        Ok(())
    } else {
        Err(ConfigError::new(field, format!("must have {want} entries for this configuration, got {len}")))
    }
}

/// Checks that an integer is in `[lo, hi]`.
pub(crate) fn check_int<T: PartialOrd + fmt::Display + Copy>(
    field: &str,
    value: T,
    lo: T,
    hi: T,
) -> Result<(), ConfigError> {
    if value >= lo && value <= hi {
        Ok(())
    } else {
        Err(ConfigError::new(field, format!("must be an integer in [{lo}, {hi}], got {value}")))
    }
}
