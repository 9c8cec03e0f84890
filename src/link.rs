//! The share-link codec: a whole experiment ([`Config`]: world, rules,
//! phases, parameters, seed) as a short URL-safe string, used by the page's
//! URL hash and by `nestedq run --link`.
//!
//! Format: `v1.` followed by the URL-safe, unpadded base64 of the raw-DEFLATE
//! compressed compact JSON of the configuration, then `~` and the tag of the
//! engine that wrote it ([`crate::version::TAG`], `0.1.0+1a2b3c4`). The
//! leading `v1` is the link format's version; the configuration inside
//! carries its own `version`. The engine tag sits outside the configuration:
//! it changes no run and no checksum, and only lets a reader say that the
//! link was made by another engine (whose run may differ). Links written
//! before the tag existed have none and open as before. A link may be given
//! whole (`http://…/#v1.…`), as a hash (`#v1.…`) or bare. The page may add
//! its own parameters after the payload, each after a `&` (`#v1.…~tag&seeds=8`,
//! the Seeds panel's N): they are the page's, outside the configuration, and
//! the engine ignores everything from the first `&` on.

use base64::Engine;
use base64::engine::general_purpose::URL_SAFE_NO_PAD;

use crate::config::{Config, MAX_CONFIG_BYTES};
use crate::error::ConfigError;
use crate::version;

/// The link format this build writes and reads.
pub const LINK_VERSION: u32 = 1;
/// Longest link payload accepted, in characters (a few hundred is typical).
pub const MAX_LINK_CHARS: usize = 64 * 1024;
/// Longest engine tag accepted after the `~`, in characters.
pub const MAX_ENGINE_TAG_CHARS: usize = 64;

/// The address of the published playground, which `nestedq link` puts in
/// front of the payload: the one place it is set. Empty while the site is not
/// published; then `nestedq link` prints the bare payload unless given `--base`.
pub const PUBLISHED_PAGE: &str = "";

/// A whole share link: the page's address `base` (http or https, without a
/// fragment; a trailing `#` is dropped) followed by `#` and the payload.
pub fn with_base(base: &str, config: &Config) -> Result<String, ConfigError> {
    let base = base.trim().trim_end_matches('#');
    let err = |message: &str| ConfigError::new("--base", format!("{message}, got \"{base}\""));
    if !(base.starts_with("https://") || base.starts_with("http://")) {
        return Err(err("must be the page's http:// or https:// address"));
    }
    if base.contains('#') || base.chars().any(char::is_whitespace) {
        return Err(err("must be an address without a fragment (#…) or spaces"));
    }
    Ok(format!("{base}#{}", encode(config)))
}

/// The link payload (what goes after `#`) for `config`, tagged with this
/// engine's version.
pub fn encode(config: &Config) -> String {
    let json = config.to_json_compact();
    let packed = miniz_oxide::deflate::compress_to_vec(json.as_bytes(), 9);
    format!("v{LINK_VERSION}.{}~{}", URL_SAFE_NO_PAD.encode(packed), version::TAG)
}

/// The tag of the engine that made `link` (`0.1.0+1a2b3c4`), or `None` for a
/// link made before links carried one. Errors as [`decode`] does for what it
/// checks: the link's length and the tag's characters.
pub fn engine(link: &str) -> Result<Option<String>, ConfigError> {
    Ok(split(link)?.1.map(str::to_string))
}

/// The payload of `link` (after any `#`) and its engine tag, both checked.
fn split(link: &str) -> Result<(&str, Option<&str>), ConfigError> {
    let err = |message: String| ConfigError::new("link", message);
    let link = link.trim();
    let payload = match link.find('#') {
        Some(i) => &link[i + 1..],
        None => link,
    };
    if payload.len() > MAX_LINK_CHARS {
        return Err(err(format!("is {} characters long; at most {MAX_LINK_CHARS} are accepted", payload.len())));
    }
    // The page's parameters (`&seeds=8`) are not the engine's: no payload or
    // tag character is `&`.
    let payload = payload.split_once('&').map_or(payload, |(p, _)| p);
    if payload.is_empty() {
        return Err(err("is empty: expected `v1.` followed by the encoded experiment".into()));
    }
    let Some((payload, tag)) = payload.split_once('~') else { return Ok((payload, None)) };
    let tag_char = |c: char| c.is_ascii_alphanumeric() || matches!(c, '.' | '+' | '-' | '_');
    if tag.is_empty() || tag.chars().count() > MAX_ENGINE_TAG_CHARS || !tag.chars().all(tag_char) {
        return Err(err(format!(
            "has a malformed engine tag after `~`: expected 1–{MAX_ENGINE_TAG_CHARS} letters, digits, `.`, `+`, `-` or `_` \
             (like `{}`), got `{}`",
            version::TAG,
            preview(tag)
        )));
    }
    Ok((payload, Some(tag)))
}

/// The configuration a link describes, validated. Errors say what was wrong
/// with the link (`link: …`) or name the configuration field at fault. The
/// engine tag, if any, is checked but does not change the configuration.
pub fn decode(link: &str) -> Result<Config, ConfigError> {
    let err = |message: String| ConfigError::new("link", message);
    let (payload, _) = split(link)?;
    let (version, body) = payload
        .split_once('.')
        .ok_or_else(|| err("has no version: expected `v1.` followed by the encoded experiment".into()))?;
    let version: u32 = version
        .strip_prefix('v')
        .and_then(|v| v.parse().ok())
        .ok_or_else(|| err(format!("has no version: expected `v{LINK_VERSION}.`, got `{}`", preview(version))))?;
    if version > LINK_VERSION {
        return Err(err(format!(
            "was made by a newer playground (link version {version}; this one reads up to {LINK_VERSION})"
        )));
    }
    if version != LINK_VERSION {
        return Err(err(format!("has unknown version {version}; this playground reads version {LINK_VERSION}")));
    }
    let packed = URL_SAFE_NO_PAD
        .decode(body.trim_end_matches('='))
        .map_err(|e| err(format!("is truncated or mistyped: it is not valid base64 ({e})")))?;
    let json = miniz_oxide::inflate::decompress_to_vec_with_limit(&packed, MAX_CONFIG_BYTES).map_err(|e| {
        if e.status == miniz_oxide::inflate::TINFLStatus::HasMoreOutput {
            err(format!("expands to more than {MAX_CONFIG_BYTES} bytes"))
        } else {
            err("is truncated or corrupt: its compressed data does not decode".into())
        }
    })?;
    let json = String::from_utf8(json).map_err(|_| err("is corrupt: it does not decode to text".into()))?;
    Config::from_json(&json)
}

/// At most 20 characters of `s`, for messages.
fn preview(s: &str) -> String {
    let mut p: String = s.chars().take(20).collect();
    if s.chars().count() > 20 {
        p.push('…');
    }
    p
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::presets;

    #[test]
    fn every_preset_round_trips_and_stays_short() {
        for name in presets::PRESETS {
            let mut c = presets::preset(name).unwrap();
            c.seed = 123_456_789;
            let link = encode(&c);
            assert!(link.len() < 1200, "{name}: {} characters", link.len());
            assert_eq!(decode(&link).unwrap(), c, "{name}");
            assert_eq!(decode(&format!("http://127.0.0.1:8000/#{link}")).unwrap(), c);
            assert_eq!(decode(&format!("#{link}")).unwrap(), c);
        }
    }

    #[test]
    fn bad_links_say_what_is_wrong() {
        let tagged = encode(&presets::preset("eq16").unwrap());
        let good = tagged.split_once('~').unwrap().0;
        let long_tag = format!("{good}~{}", "1".repeat(MAX_ENGINE_TAG_CHARS + 1));
        let cases = [
            ("", "is empty"),
            ("#", "is empty"),
            ("hello", "has no version"),
            ("x1.abc", "has no version"),
            ("v9.abc", "newer playground"),
            ("v0.abc", "unknown version 0"),
            ("v1.!!!", "not valid base64"),
            (&good[..good.len() / 2], "truncated"),
            (&good[..good.len() - 3], "truncated"),
            (&format!("{good}~"), "malformed engine tag"),
            (&format!("{good}~<b>x</b>"), "malformed engine tag"),
            (&long_tag, "malformed engine tag"),
            (&format!("{}~0.1.0", &good[..good.len() - 3]), "truncated"),
        ];
        for (link, want) in cases {
            let e = decode(link).unwrap_err();
            assert_eq!(e.field, "link", "{link}: {e}");
            assert!(e.message.contains(want), "{link}: {e}");
        }
        let huge = format!("v1.{}", "A".repeat(MAX_LINK_CHARS));
        assert!(decode(&huge).unwrap_err().message.contains("at most"));
    }

    #[test]
    fn the_engine_tag_rides_beside_the_configuration() {
        let c = presets::preset("routes").unwrap();
        let link = encode(&c);
        assert!(link.ends_with(&format!("~{}", version::TAG)), "{link}");
        assert_eq!(engine(&link).unwrap().as_deref(), Some(version::TAG));
        // A link from before the tag existed opens as before, with no tag.
        let (untagged, _) = link.split_once('~').unwrap();
        assert_eq!(decode(untagged).unwrap(), c);
        assert_eq!(engine(&format!("http://127.0.0.1:8000/#{untagged}")).unwrap(), None);
        // Another engine's tag changes nothing in the configuration.
        let other = format!("https://example.org/#{untagged}~9.9.9+0000000");
        assert_eq!(decode(&other).unwrap(), c);
        assert_eq!(engine(&other).unwrap().as_deref(), Some("9.9.9+0000000"));
        assert_eq!(engine("v1.x~<i>").unwrap_err().field, "link");
    }

    #[test]
    fn the_page_parameters_after_an_ampersand_change_nothing() {
        let c = presets::preset("eq16").unwrap();
        let link = encode(&c);
        for with in [format!("{link}&seeds=8"), format!("http://x/#{link}&seeds=64&other=1"), format!("#{link}&")] {
            assert_eq!(decode(&with).unwrap(), c, "{with}");
            assert_eq!(engine(&with).unwrap().as_deref(), Some(version::TAG));
        }
        let (untagged, _) = link.split_once('~').unwrap();
        assert_eq!(decode(&format!("{untagged}&seeds=8")).unwrap(), c);
        assert_eq!(decode("&seeds=8").unwrap_err().field, "link");
    }

    #[test]
    fn a_decompression_bomb_is_refused() {
        let bomb = miniz_oxide::deflate::compress_to_vec(&vec![b' '; MAX_CONFIG_BYTES + 1], 9);
        let link = format!("v1.{}", URL_SAFE_NO_PAD.encode(bomb));
        assert!(link.len() < MAX_LINK_CHARS);
        assert!(decode(&link).unwrap_err().message.contains("expands to more than"));
    }

    #[test]
    fn invalid_configurations_name_their_field() {
        let mut c = presets::preset("eq16").unwrap();
        c.learner.gamma = crate::config::Gamma::Value(2.0);
        let e = decode(&encode(&c)).unwrap_err();
        assert_eq!(e.field, "learner.gamma");
    }
}
