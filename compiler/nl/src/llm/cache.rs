//! The content-addressed answer cache and the record/replay files.
//!
//! Both are JSON files named by a key. A cache entry ([`super::request::cache_key`]:
//! server, preset, prompt version, request) keeps the response body of a successful
//! exchange and a sha256 of its key and body, checked on every read. A record
//! ([`super::request::request_key`]: prompt version and request only, so replays work
//! whatever the URL) keeps the request body, the status, the kept headers and the body.
//! Whatever is written has the API key redacted first, in every escaping.

use super::client::Exchange;
use super::request::CACHE_FORMAT;
use serde::{Deserialize, Serialize};
use serde_json::Value;
use std::path::{Path, PathBuf};

/// One recorded exchange, as written by `--record` and read by `--replay`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Record {
    /// Content address of the request.
    pub key: String,
    /// Prompt version the request was built with.
    pub prompt_version: String,
    /// Preset name.
    pub preset: String,
    /// The instruction being parsed.
    pub instruction: String,
    /// Its scope (`offline` or `online`), which the request does not carry.
    #[serde(default)]
    pub scope: Option<String>,
    /// 0 for the first request, then 1, 2 ... for repair rounds.
    pub round: u32,
    /// The request.
    pub request: RecordedRequest,
    /// The response.
    pub response: RecordedResponse,
}

/// The request half of a record.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RecordedRequest {
    /// URL path, such as `/v1/chat/completions`.
    pub path: String,
    /// JSON body as sent (the key is only ever in a header, never here).
    pub body: Value,
}

/// The response half of a record.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RecordedResponse {
    /// HTTP status.
    pub status: u16,
    /// Kept headers (`content-type`, `retry-after`).
    #[serde(default)]
    pub headers: Vec<(String, String)>,
    /// The body as received.
    pub body: String,
}

impl RecordedResponse {
    /// Returns the response as an exchange.
    pub fn exchange(&self) -> Exchange {
        Exchange {
            status: self.status,
            headers: self.headers.clone(),
            body: self.body.clone(),
        }
    }
}

/// A cache entry: what produced it, the response body and its checksum.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct Entry {
    /// [`CACHE_FORMAT`]; entries without it are of the first format and are ignored.
    format: u32,
    key: String,
    prompt_version: String,
    base_url: String,
    preset: String,
    model: String,
    instruction: String,
    body: String,
    /// sha256 of the key, a line feed and the body.
    sha256: String,
}

/// What produced a cache entry, stored beside the body for people reading the cache.
#[derive(Debug, Clone, Copy)]
pub struct Origin<'a> {
    /// Base URL of the server.
    pub base_url: &'a str,
    /// Preset name.
    pub preset: &'a str,
    /// Model name.
    pub model: &'a str,
    /// The instruction.
    pub instruction: &'a str,
}

/// What a cache look-up found.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Lookup {
    /// A sound entry: the response body.
    Hit(String),
    /// No entry, or one of an older format.
    Miss,
    /// An entry that fails its integrity check: why.
    Corrupt(String),
}

fn checksum(key: &str, body: &str) -> String {
    super::request::sha256_hex(&format!("{key}\n{body}"))
}

/// Returns the file of a key inside a directory.
pub fn path_of(dir: &Path, key: &str) -> PathBuf {
    dir.join(format!("{key}.json"))
}

/// Reads a record; `None` when there is none (or it cannot be read).
pub fn read_record(dir: &Path, key: &str) -> Option<Record> {
    let text = std::fs::read_to_string(path_of(dir, key)).ok()?;
    serde_json::from_str(&text).ok()
}

/// Writes a record, creating the directory.
pub fn write_record(dir: &Path, record: &Record) -> Result<(), String> {
    let text = serde_json::to_string_pretty(record).map_err(|e| e.to_string())?;
    write_file(dir, &record.key, &text)
}

/// Looks a key up in the cache: the body of a sound entry, a miss (no entry, or one of
/// an older format), or why an entry is refused.
pub fn read_cached(dir: &Path, key: &str) -> Lookup {
    let path = path_of(dir, key);
    let Ok(text) = std::fs::read_to_string(&path) else {
        return Lookup::Miss;
    };
    let value: Value = match serde_json::from_str(&text) {
        Ok(v) => v,
        Err(e) => return Lookup::Corrupt(format!("`{}` is not JSON: {e}", path.display())),
    };
    match value.get("format").and_then(Value::as_u64) {
        None => return Lookup::Miss,
        Some(n) if n != u64::from(CACHE_FORMAT) => return Lookup::Miss,
        Some(_) => {}
    }
    let entry: Entry = match serde_json::from_value(value) {
        Ok(e) => e,
        Err(e) => return Lookup::Corrupt(format!("`{}` is not a cache entry: {e}", path.display())),
    };
    if entry.key != key {
        return Lookup::Corrupt(format!("`{}` holds the entry of another key", path.display()));
    }
    if entry.sha256 != checksum(key, &entry.body) {
        return Lookup::Corrupt(format!(
            "the checksum of `{}` does not match its contents (edited or damaged)",
            path.display()
        ));
    }
    Lookup::Hit(entry.body)
}

/// Stores a response body (already redacted) under its key, with its checksum.
pub fn write_cached(dir: &Path, key: &str, origin: Origin<'_>, body: &str) -> Result<(), String> {
    let entry = Entry {
        format: CACHE_FORMAT,
        key: key.to_string(),
        prompt_version: super::prompt::PROMPT_VERSION.to_string(),
        base_url: origin.base_url.to_string(),
        preset: origin.preset.to_string(),
        model: origin.model.to_string(),
        instruction: origin.instruction.to_string(),
        body: body.to_string(),
        sha256: checksum(key, body),
    };
    let text = serde_json::to_string_pretty(&entry).map_err(|e| e.to_string())?;
    write_file(dir, key, &text)
}

/// Writes atomically: a temporary file, then a rename.
fn write_file(dir: &Path, key: &str, text: &str) -> Result<(), String> {
    std::fs::create_dir_all(dir).map_err(|e| format!("cannot create `{}`: {e}", dir.display()))?;
    let path = path_of(dir, key);
    let tmp = dir.join(format!(".{key}.{}.tmp", std::process::id()));
    std::fs::write(&tmp, text).map_err(|e| format!("cannot write `{}`: {e}", tmp.display()))?;
    std::fs::rename(&tmp, &path).map_err(|e| format!("cannot write `{}`: {e}", path.display()))
}

#[cfg(test)]
mod tests {
    use super::*;

    const ORIGIN: Origin<'static> = Origin {
        base_url: "http://127.0.0.1:1/v1",
        preset: "llamacpp",
        model: "m",
        instruction: "avoid the grass",
    };

    #[test]
    fn entries_round_trip_and_edits_are_refused() {
        let dir = tempfile::tempdir().unwrap();
        let key = "k".repeat(64);
        assert_eq!(read_cached(dir.path(), &key), Lookup::Miss);
        write_cached(dir.path(), &key, ORIGIN, "{\"choices\":[]}").unwrap();
        assert_eq!(read_cached(dir.path(), &key), Lookup::Hit("{\"choices\":[]}".into()));
        let path = path_of(dir.path(), &key);
        let text = std::fs::read_to_string(&path).unwrap().replace("choices", "chooses");
        std::fs::write(&path, text).unwrap();
        assert!(matches!(read_cached(dir.path(), &key), Lookup::Corrupt(why) if why.contains("checksum")));
        std::fs::write(&path, "{not json").unwrap();
        assert!(matches!(read_cached(dir.path(), &key), Lookup::Corrupt(_)));
    }

    #[test]
    fn old_format_entries_are_misses() {
        let dir = tempfile::tempdir().unwrap();
        let key = "a".repeat(64);
        let old = serde_json::json!({
            "key": key, "prompt_version": "normnav-llm-prompt-9", "model": "m",
            "instruction": "avoid the grass", "body": "{}",
        });
        std::fs::write(path_of(dir.path(), &key), old.to_string()).unwrap();
        assert_eq!(read_cached(dir.path(), &key), Lookup::Miss);
    }
}
