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
        Err(ConfigError::new(field, format!("must be a number in [{lo}, {hi}], got {}", short(value))))
    }
}

/// `x` as a user typed it: 0.2, 7, −3 as they are, but 1e308 as `1e308`, not
/// its 309 digits (and 1e-9 as `1e-9`).
fn short(x: f64) -> String {
    let a = x.abs();
    if a != 0.0 && a.is_finite() && !(1e-6..1e16).contains(&a) { format!("{x:e}") } else { x.to_string() }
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
        let at_root = path == ".";
        let field = match (path.as_str(), prefix) {
            (".", _) => prefix.to_string(),
            (_, "") => path,
            _ => format!("{prefix}.{path}"),
        };
        let message = e.into_inner().to_string();
        // A value of the wrong kind at a named field: the path says where, so
        // the parser's "at line 1 column 342" is noise (a syntax error keeps it).
        let wrong_value = ["invalid ", "unknown ", "missing "].iter().any(|p| message.starts_with(p));
        let message = if at_root || !wrong_value { message } else { plain(strip_location(&message)) };
        ConfigError::new(field, message)
    })
}

/// The message without serde_json's trailing " at line L column C".
fn strip_location(message: &str) -> &str {
    match message.rfind(" at line ") {
        Some(i) if message[i + 9..].split_once(" column ").is_some_and(|(l, c)| is_digits(l) && is_digits(c)) => {
            &message[..i]
        }
        _ => message,
    }
}

fn is_digits(s: &str) -> bool {
    !s.is_empty() && s.bytes().all(|b| b.is_ascii_digit())
}

/// serde's words for a whole-number field given something else ("invalid
/// value: integer `-5`, expected u32") in a user's words: "must be a whole
/// number, 0 or more, got -5". The field's own range is checked once the value
/// is a whole number. Any other message is kept as it is.
fn plain(message: &str) -> String {
    let Some((given, expected)) = message.split_once(", expected ") else { return message.to_string() };
    let unsigned = matches!(expected, "u8" | "u16" | "u32" | "u64" | "usize");
    if !unsigned {
        return message.to_string();
    }
    let quoted = |s: &str| s.split('`').nth(1).map(str::to_string);
    if let Some(n) = given.strip_prefix("invalid value: integer ").and_then(quoted) {
        return if n.starts_with('-') {
            format!("must be a whole number, 0 or more, got {n}")
        } else {
            format!("is too large, got {n}")
        };
    }
    if let Some(x) = given.strip_prefix("invalid type: floating point ").and_then(quoted) {
        return format!("must be a whole number, got {x}");
    }
    if let Some(what) = given.strip_prefix("invalid type: ") {
        return format!("must be a whole number, got {what}");
    }
    message.to_string()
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

/// Checks that every number in `values` (f64, or a narrow table's f32) is
/// finite (loaded snapshots).
pub(crate) fn check_finite<V: crate::values::Value>(field: &str, values: &[V]) -> Result<(), ConfigError> {
    match values.iter().position(|v| !v.get().is_finite()) {
        None => Ok(()),
        Some(i) => Err(ConfigError::new(
            format!("{field}[{i}]"),
            format!("must be a finite number, got {}", short(values[i].get())),
        )),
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

#[cfg(test)]
mod tests {
    use super::*;

    #[derive(Debug, serde::Deserialize)]
    #[allow(dead_code)]
    struct Learner {
        max_skill_steps: u32,
        light: Option<crate::world::Light>,
    }

    fn refusal(json: &str) -> String {
        from_json_at::<Learner>("learner", json, 1 << 10).unwrap_err().to_string()
    }

    #[test]
    fn a_whole_number_field_given_something_else_is_refused_in_words_without_the_parsers_position() {
        assert_eq!(
            refusal(r#"{"max_skill_steps": -5}"#),
            "learner.max_skill_steps: must be a whole number, 0 or more, got -5"
        );
        assert_eq!(refusal(r#"{"max_skill_steps": 2.5}"#), "learner.max_skill_steps: must be a whole number, got 2.5");
        assert_eq!(
            refusal(r#"{"max_skill_steps": 99999999999}"#),
            "learner.max_skill_steps: is too large, got 99999999999"
        );
        assert_eq!(
            refusal(r#"{"max_skill_steps": "x"}"#),
            r#"learner.max_skill_steps: must be a whole number, got string "x""#
        );
        assert_eq!(
            refusal(r#"{"max_skill_steps": 5, "light": "red"}"#),
            "learner.light: unknown variant `red`, expected one of `none`, `blue`, `green`"
        );
    }

    #[test]
    fn a_number_out_of_range_is_echoed_as_typed_not_as_hundreds_of_digits() {
        let e = check_range("learner.gamma", 1e308, 0.0, 1.0).unwrap_err();
        assert_eq!(e.to_string(), "learner.gamma: must be a number in [0, 1], got 1e308");
        assert_eq!(check_range("g", 7.0, 0.0, 1.0).unwrap_err().message, "must be a number in [0, 1], got 7");
        assert_eq!(check_range("g", -0.25, 0.0, 1.0).unwrap_err().message, "must be a number in [0, 1], got -0.25");
        assert_eq!(check_range("g", 1e-9, 0.5, 1.0).unwrap_err().message, "must be a number in [0.5, 1], got 1e-9");
    }

    #[test]
    fn a_syntax_error_keeps_the_parsers_position() {
        assert_eq!(refusal("{\"max_skill_steps\":\n }"), "learner.max_skill_steps: expected value at line 2 column 2");
        assert!(refusal("{").contains("at line 1 column 1"), "{}", refusal("{"));
    }
}
