//! The content-addressed answer cache and the record/replay files.
//!
//! Both are JSON files named by the request's key ([`super::request::cache_key`]). A
//! cache entry keeps the response body of a successful exchange; a record keeps the
//! request body (which never holds the API key), the status, the kept headers and the
//! body, with any echo of the key scrubbed.

use super::client::Exchange;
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

/// A cache entry: what produced it and the response body.
#[derive(Debug, Clone, Serialize, Deserialize)]
struct Entry {
    key: String,
    prompt_version: String,
    model: String,
    instruction: String,
    body: String,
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

/// Reads the cached response body of a key.
pub fn read_cached(dir: &Path, key: &str) -> Option<String> {
    let text = std::fs::read_to_string(path_of(dir, key)).ok()?;
    let entry: Entry = serde_json::from_str(&text).ok()?;
    (entry.key == key).then_some(entry.body)
}

/// Stores a response body under its key.
pub fn write_cached(dir: &Path, key: &str, model: &str, instruction: &str, body: &str) -> Result<(), String> {
    let entry = Entry {
        key: key.to_string(),
        prompt_version: super::prompt::PROMPT_VERSION.to_string(),
        model: model.to_string(),
        instruction: instruction.to_string(),
        body: body.to_string(),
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
