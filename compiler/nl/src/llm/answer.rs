//! Reading what the model said: the chat-completion envelope first, then the answer
//! text, which may be JSON rules, rule-language lines or a refusal.

use serde::Serialize;
use serde_json::Value;

/// The useful part of a chat-completion response.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Reply {
    /// The message text.
    pub content: String,
    /// `stop`, `length`, ... when the server says.
    pub finish_reason: Option<String>,
    /// OpenAI's `message.refusal`.
    pub refusal: Option<String>,
}

/// Why a response body is not a usable chat completion.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum EnvelopeError {
    /// Not JSON, or JSON of the wrong shape.
    Malformed(String),
    /// `choices` is missing or empty, or the message has no content.
    NoChoices(String),
}

/// Extracts the first choice of an OpenAI-style response or the message of an Ollama one.
pub fn parse_envelope(body: &str) -> Result<Reply, EnvelopeError> {
    let value: Value = serde_json::from_str(body).map_err(|e| EnvelopeError::Malformed(format!("not JSON: {e}")))?;
    let Some(object) = value.as_object() else {
        return Err(EnvelopeError::Malformed("the body is not a JSON object".into()));
    };
    if let Some(message) = object.get("message").filter(|_| !object.contains_key("choices")) {
        let finish = object.get("done_reason").and_then(Value::as_str).map(str::to_string);
        return reply_from_message(message, finish);
    }
    let choices = match object.get("choices") {
        Some(Value::Array(c)) => c,
        Some(_) => return Err(EnvelopeError::Malformed("`choices` is not an array".into())),
        None => return Err(EnvelopeError::NoChoices("the response has no `choices`".into())),
    };
    let Some(first) = choices.first() else {
        return Err(EnvelopeError::NoChoices("`choices` is empty".into()));
    };
    let finish = first.get("finish_reason").and_then(Value::as_str).map(str::to_string);
    let message = first
        .get("message")
        .ok_or_else(|| EnvelopeError::Malformed("the first choice has no `message`".into()))?;
    reply_from_message(message, finish)
}

fn reply_from_message(message: &Value, finish_reason: Option<String>) -> Result<Reply, EnvelopeError> {
    let refusal = message.get("refusal").and_then(Value::as_str).map(str::to_string);
    let content = match message.get("content") {
        Some(Value::String(s)) => s.clone(),
        Some(Value::Null) | None if refusal.is_some() => String::new(),
        Some(Value::Null) | None => return Err(EnvelopeError::NoChoices("the message has no content".into())),
        Some(_) => return Err(EnvelopeError::Malformed("the message content is not text".into())),
    };
    Ok(Reply {
        content,
        finish_reason,
        refusal,
    })
}

/// One rule as the model wrote it, before ontology resolution and type checks.
#[derive(Debug, Clone, PartialEq, Eq, Serialize)]
pub struct RawRule {
    /// Object as written, `None` for robot-wide.
    pub object: Option<String>,
    /// Side as written.
    pub side: Option<String>,
    /// Speed as written.
    pub speed: Option<String>,
    /// Traversability as written.
    pub traversable: Option<String>,
    /// Scope as written (the section header decides; this is only reported).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub scope: Option<String>,
    /// What an object the ontology does not know is (`region`, `soft obstacle`, ...), as
    /// written; it becomes a class declaration.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub kind: Option<String>,
}

impl RawRule {
    /// Returns whether no field is set.
    pub fn is_empty(&self) -> bool {
        self.side.is_none() && self.speed.is_none() && self.traversable.is_none()
    }
}

/// What the answer text says.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Answer {
    /// JSON rules.
    Rules(Vec<RawRule>),
    /// Rule-language text, to be parsed by the grammar.
    RuleText(String),
    /// The model declined, with its reason.
    Refusal(String),
    /// Neither: the reason, for the repair round.
    Unusable(String),
}

/// Classifies the answer text of a reply.
pub fn parse_answer(reply: &Reply) -> Answer {
    if let Some(reason) = reply.refusal.as_deref().filter(|r| !r.trim().is_empty()) {
        return Answer::Refusal(reason.trim().to_string());
    }
    let text = strip_fence(reply.content.trim());
    if text.is_empty() {
        return Answer::Unusable("the answer is empty".into());
    }
    if text.starts_with('{') || text.starts_with('[') {
        return json_answer(text);
    }
    if let Some(reason) = text_refusal(text) {
        return Answer::Refusal(reason);
    }
    Answer::RuleText(text.to_string())
}

/// Removes a surrounding Markdown code fence (```json ... ```).
pub fn strip_fence(text: &str) -> &str {
    let Some(rest) = text.strip_prefix("```") else {
        return text;
    };
    let body = rest.split_once('\n').map_or("", |(_, b)| b);
    body.trim_end().strip_suffix("```").unwrap_or(body).trim()
}

fn json_answer(text: &str) -> Answer {
    match serde_json::from_str::<Value>(text) {
        Ok(value) => rules_from_json(&value),
        Err(e) => Answer::Unusable(format!("the answer is not valid JSON: {e}")),
    }
}

fn rules_from_json(value: &Value) -> Answer {
    match value {
        Value::Array(items) => rules_from_items(items),
        Value::Object(map) => {
            let refusal = map
                .get("refusal")
                .and_then(Value::as_str)
                .map(str::trim)
                .filter(|r| !r.is_empty());
            match (map.get("rules"), refusal) {
                (Some(Value::Array(items)), None) => rules_from_items(items),
                (Some(Value::Array(items)), Some(r)) if items.is_empty() => Answer::Refusal(r.to_string()),
                (Some(Value::Array(_)), Some(r)) => Answer::Unusable(format!(
                    "the answer gives rules and also refuses (`{r}`); give either rules or a refusal"
                )),
                (None, Some(r)) => Answer::Refusal(r.to_string()),
                (Some(_), _) => Answer::Unusable("`rules` must be an array of rule objects".into()),
                (None, None) if map.contains_key("object") => rules_from_items(std::slice::from_ref(value)),
                (None, None) => Answer::Unusable("the JSON answer has no `rules` array".into()),
            }
        }
        _ => Answer::Unusable("the JSON answer must be an object with a `rules` array".into()),
    }
}

fn rules_from_items(items: &[Value]) -> Answer {
    let mut rules = Vec::new();
    for (i, item) in items.iter().enumerate() {
        match raw_rule(item) {
            Ok(rule) => rules.push(rule),
            Err(e) => return Answer::Unusable(format!("rule {}: {e}", i + 1)),
        }
    }
    Answer::Rules(rules)
}

fn raw_rule(item: &Value) -> Result<RawRule, String> {
    let Value::Object(map) = item else {
        return Err("a rule must be a JSON object".into());
    };
    let field = |name: &str| text_value(map.get(name), name);
    Ok(RawRule {
        object: field("object")?,
        side: field("side")?,
        speed: field("speed")?,
        traversable: field("traversable")?,
        scope: field("scope")?,
        kind: field("kind")?,
    })
}

fn text_value(value: Option<&Value>, name: &str) -> Result<Option<String>, String> {
    match value {
        None | Some(Value::Null) => Ok(None),
        Some(Value::String(s)) => {
            let t = s.trim();
            let none = t.is_empty() || ["null", "none", "n/a"].contains(&t.to_ascii_lowercase().as_str());
            Ok((!none).then(|| t.to_string()))
        }
        Some(Value::Bool(b)) => Ok(Some(if *b { "yes" } else { "no" }.to_string())),
        Some(other) => Err(format!("`{name}` must be a string or null, found `{other}`")),
    }
}

/// Recognises refusals written as text: `# refusal: reason`, "I'm sorry, I can't ...".
fn text_refusal(text: &str) -> Option<String> {
    let first = text.lines().next().unwrap_or("").trim();
    if let Some(reason) = first
        .strip_prefix('#')
        .map(str::trim)
        .and_then(|r| r.strip_prefix("refusal:"))
    {
        return Some(reason.trim().to_string());
    }
    let lower = first.to_lowercase();
    let openers = [
        "i'm sorry",
        "i am sorry",
        "sorry,",
        "i can't",
        "i cannot",
        "i won't",
        "i will not",
        "as an ai",
    ];
    openers.iter().any(|o| lower.starts_with(o)).then(|| first.to_string())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn reply(content: &str) -> Reply {
        Reply {
            content: content.into(),
            finish_reason: Some("stop".into()),
            refusal: None,
        }
    }

    #[test]
    fn reads_openai_and_ollama_envelopes() {
        let openai = r#"{"choices":[{"message":{"role":"assistant","content":"x"},"finish_reason":"length"}]}"#;
        assert_eq!(parse_envelope(openai).unwrap().finish_reason.as_deref(), Some("length"));
        let ollama = r#"{"message":{"role":"assistant","content":"y"},"done_reason":"stop"}"#;
        assert_eq!(parse_envelope(ollama).unwrap().content, "y");
        assert!(matches!(
            parse_envelope(r#"{"choices":[]}"#),
            Err(EnvelopeError::NoChoices(_))
        ));
        assert!(matches!(parse_envelope("<html>"), Err(EnvelopeError::Malformed(_))));
    }

    #[test]
    fn json_rules_are_lenient_about_nulls_and_fences() {
        let a = parse_answer(&reply(
            "```json\n{\"rules\":[{\"object\":\"car\",\"side\":\"left\",\"speed\":\"\",\"traversable\":false}]}\n```",
        ));
        let Answer::Rules(rules) = a else { panic!("{a:?}") };
        assert_eq!(rules.len(), 1);
        assert_eq!(rules[0].speed, None);
        assert_eq!(rules[0].traversable.as_deref(), Some("no"));
    }

    #[test]
    fn refusals_in_every_form() {
        let json = parse_answer(&reply(r#"{"rules":[],"refusal":"not a constraint"}"#));
        assert_eq!(json, Answer::Refusal("not a constraint".into()));
        assert!(matches!(parse_answer(&reply("# refusal: unsafe")), Answer::Refusal(r) if r == "unsafe"));
        assert!(matches!(
            parse_answer(&reply("I'm sorry, I can't help")),
            Answer::Refusal(_)
        ));
    }

    #[test]
    fn broken_json_is_unusable_and_text_is_rule_text() {
        assert!(matches!(parse_answer(&reply("{\"rules\": [")), Answer::Unusable(_)));
        assert!(matches!(parse_answer(&reply("car: side left")), Answer::RuleText(_)));
        assert!(matches!(
            parse_answer(&reply(r#"{"rules":[{"object":3}]}"#)),
            Answer::Unusable(_)
        ));
    }
}
