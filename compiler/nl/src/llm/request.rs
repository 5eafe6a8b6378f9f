//! The request body for each preset, the JSON schema of the answer and the cache key.

use super::config::{LlmConfig, Preset};
use super::prompt::{Message, PROMPT_VERSION};
use serde_json::{json, Value};
use sha2::{Digest, Sha256};
use vocab::{Side, Speed, Traversable};

/// Returns the JSON schema of an answer: `{"rules": [...], "refusal": string|null}`.
///
/// With `strict` (OpenAI) every property is required. Otherwise `refusal` is optional,
/// which also makes llama.cpp's schema grammar (used by Ollama too) put `rules` first:
/// it orders required properties before optional ones, and JSON objects here are
/// serialised with sorted keys, which would put `refusal` first.
pub fn answer_schema(strict: bool) -> Value {
    let nullable_enum = |values: &[&str]| {
        let mut all: Vec<Value> = values.iter().map(|v| json!(v)).collect();
        all.push(Value::Null);
        json!({ "type": ["string", "null"], "enum": all })
    };
    let rule = json!({
        "type": "object",
        "properties": {
            "object": { "type": ["string", "null"] },
            "side": nullable_enum(Side::WORDS),
            "speed": nullable_enum(Speed::WORDS),
            "traversable": nullable_enum(Traversable::WORDS),
        },
        "required": ["object", "side", "speed", "traversable"],
        "additionalProperties": false,
    });
    json!({
        "type": "object",
        "properties": {
            "rules": { "type": "array", "items": rule },
            "refusal": { "type": ["string", "null"] },
        },
        "required": if strict { json!(["rules", "refusal"]) } else { json!(["rules"]) },
        "additionalProperties": false,
    })
}

/// Returns the request body for a conversation; `grammar` is a GBNF grammar (llama.cpp only).
pub fn body(config: &LlmConfig, messages: &[Message], grammar: Option<&str>) -> Value {
    let mut body = json!({
        "model": config.model,
        "messages": messages,
        "temperature": config.temperature,
    });
    let extra = match config.preset {
        Preset::DashScope => json!({
            "max_tokens": config.max_tokens,
            "response_format": { "type": "json_object" },
        }),
        Preset::OpenAi => json!({
            "max_tokens": config.max_tokens,
            "response_format": {
                "type": "json_schema",
                "json_schema": { "name": "normnav_rules", "strict": true, "schema": answer_schema(true) },
            },
        }),
        Preset::Ollama => json!({
            "stream": false,
            "format": answer_schema(false),
            "options": { "temperature": config.temperature, "num_predict": config.max_tokens },
        }),
        Preset::LlamaCpp => llama_fields(config, grammar),
    };
    if let (Some(target), Some(fields)) = (body.as_object_mut(), extra.as_object()) {
        target.extend(fields.clone());
    }
    body
}

fn llama_fields(config: &LlmConfig, grammar: Option<&str>) -> Value {
    let mut fields = json!({ "max_tokens": config.max_tokens, "repeat_penalty": 1.0 });
    let constraint = match grammar {
        Some(g) => json!({ "grammar": g }),
        // `json_object` + `schema`: both llama-server and the llama-cpp-python server accept it.
        None => json!({ "response_format": { "type": "json_object", "schema": answer_schema(false) } }),
    };
    if let (Some(target), Some(more)) = (fields.as_object_mut(), constraint.as_object()) {
        target.extend(more.clone());
    }
    fields
}

/// Version of the answer cache's key and entry format; part of every cache key.
pub const CACHE_FORMAT: u32 = 2;

/// Returns the content address of a request: sha256 of the prompt version and the body
/// (model, preset shape, messages with the instruction). The key is never part of a body.
/// It names record files (`--record`, `--replay`), which do not depend on the server.
pub fn request_key(body: &Value) -> String {
    let mut hasher = Sha256::new();
    hasher.update(PROMPT_VERSION.as_bytes());
    hasher.update(b"\n");
    hasher.update(body.to_string().as_bytes());
    hex(&hasher.finalize())
}

/// Returns the answer cache's key of a request: sha256 of the cache format, the endpoint
/// (base URL and path), the preset, the prompt version and the body (model, sampling
/// settings, schema or grammar, the whole conversation). A second server with the same
/// model has other keys, so it is asked rather than answered from the first one's cache.
pub fn cache_key(config: &LlmConfig, body: &Value) -> String {
    let endpoint = config.endpoint();
    let endpoint = reqwest::Url::parse(&endpoint).map_or(endpoint, |u| u.to_string());
    let mut hasher = Sha256::new();
    let head = format!(
        "normnav-llm-cache-{CACHE_FORMAT}\n{endpoint}\n{}\n{PROMPT_VERSION}\n",
        config.preset.name()
    );
    hasher.update(head.as_bytes());
    hasher.update(body.to_string().as_bytes());
    hex(&hasher.finalize())
}

/// Returns the sha256 of a text, in hex.
pub fn sha256_hex(text: &str) -> String {
    hex(&Sha256::digest(text.as_bytes()))
}

fn hex(bytes: &[u8]) -> String {
    bytes.iter().map(|b| format!("{b:02x}")).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn config(preset: Preset) -> LlmConfig {
        LlmConfig::new("http://127.0.0.1:1/v1", "m", preset)
    }

    #[test]
    fn each_preset_has_its_shape() {
        let m = [Message::new("user", "JSON please")];
        let dash = body(&config(Preset::DashScope), &m, None);
        assert_eq!(dash["response_format"]["type"], "json_object");
        let openai = body(&config(Preset::OpenAi), &m, None);
        assert_eq!(openai["response_format"]["json_schema"]["strict"], true);
        let ollama = body(&config(Preset::Ollama), &m, None);
        assert_eq!(ollama["format"]["required"][0], "rules");
        assert_eq!(ollama["stream"], false);
        let llama = body(&config(Preset::LlamaCpp), &m, None);
        assert_eq!(llama["response_format"]["type"], "json_object");
        assert_eq!(llama["repeat_penalty"], 1.0);
        let gbnf = body(&config(Preset::LlamaCpp), &m, Some("root ::= \"x\""));
        assert!(gbnf.get("response_format").is_none() && gbnf["grammar"] == "root ::= \"x\"");
        assert_eq!(dash["temperature"], 0.0);
    }

    #[test]
    fn keys_depend_on_model_and_instruction() {
        let a = body(&config(Preset::LlamaCpp), &[Message::new("user", "a")], None);
        let b = body(&config(Preset::LlamaCpp), &[Message::new("user", "b")], None);
        let c = body(
            &LlmConfig::new("http://x/v1", "other", Preset::LlamaCpp),
            &[Message::new("user", "a")],
            None,
        );
        assert_ne!(request_key(&a), request_key(&b));
        assert_ne!(request_key(&a), request_key(&c));
        assert_eq!(request_key(&a), request_key(&a.clone()));
        assert_eq!(request_key(&a).len(), 64);
    }

    #[test]
    fn cache_keys_depend_on_the_server_too() {
        let m = [Message::new("user", "a")];
        let one = config(Preset::LlamaCpp);
        let two = LlmConfig::new("http://127.0.0.1:2/v1", "m", Preset::LlamaCpp);
        let (b1, b2) = (body(&one, &m, None), body(&two, &m, None));
        assert_eq!(b1, b2, "the same model and conversation");
        assert_eq!(request_key(&b1), request_key(&b2));
        assert_ne!(cache_key(&one, &b1), cache_key(&two, &b2));
        assert_eq!(cache_key(&one, &b1), cache_key(&one.clone(), &b1));
        assert_ne!(cache_key(&one, &b1), request_key(&b1));
    }
}
