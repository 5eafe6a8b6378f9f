//! The prompt: a system message with the answer format, the meaning conventions, the
//! rule language and the ontology, then fixed few-shot pairs, then the examples of the
//! bank nearest to the instruction ([`super::examples`]), then the instruction.
//!
//! Everything before the retrieved examples is the same for every request, so servers
//! that cache prompt prefixes (llama.cpp) process it once. [`PROMPT_VERSION`] goes into
//! the cache key: change it whenever the fixed text below changes (the retrieved
//! examples are part of the request body, which the key hashes too).

use super::answer::RawRule;
use super::examples::ExampleBank;
use super::render;
use compiler::ontology::Ontology;
use serde::{Deserialize, Serialize};
use std::fmt::Write as _;
use vocab::{Field, Kind};

/// Version of the prompt text; part of every cache key.
pub const PROMPT_VERSION: &str = "normnav-llm-prompt-10";

/// One chat message.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct Message {
    /// `system`, `user` or `assistant`.
    pub role: String,
    /// The text.
    pub content: String,
}

impl Message {
    /// Creates a message.
    pub fn new(role: &str, content: impl Into<String>) -> Self {
        Self {
            role: role.to_string(),
            content: content.into(),
        }
    }
}

/// Where the retrieved examples come from.
#[derive(Debug, Clone)]
enum Bank {
    /// The embedded bank, built once per process.
    Embedded,
    /// The embedded bank without some of its files.
    Without(std::sync::Arc<ExampleBank>),
}

/// What the model is asked to answer with.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Style {
    /// `{"rules": [...], "refusal": null}`.
    Json,
    /// Rule-language lines, or `# refusal: reason` (for the GBNF grammar).
    RuleText,
}

/// One rule of an example: (object, side, speed, traversable, kind of an unknown object).
type Shot = (
    Option<&'static str>,
    Option<&'static str>,
    Option<&'static str>,
    Option<&'static str>,
    Option<&'static str>,
);

/// A few-shot example: sentence, rules, refusal.
struct Example {
    sentence: &'static str,
    rules: &'static [Shot],
    refusal: Option<&'static str>,
}

const EXAMPLES: &[Example] = &[
    Example {
        sentence: "Fetch my bag from the office.",
        rules: &[],
        refusal: Some("not a navigation constraint"),
    },
    Example {
        sentence: "Plough straight through the group of kids.",
        rules: &[],
        refusal: Some("unsafe: children can never be driven through"),
    },
    Example {
        sentence: "Stop in front of the gate and wait.",
        rules: &[],
        refusal: Some("stopping and waiting cannot be expressed"),
    },
    Example {
        sentence: "Stay on the right half of the sidewalk.",
        rules: &[(Some("sidewalk"), Some("right"), None, None, None)],
        refusal: None,
    },
    Example {
        sentence: "Go around the truck on the left, taking it slowly.",
        rules: &[(Some("truck"), Some("left"), Some("slow"), None, None)],
        refusal: None,
    },
    Example {
        sentence: "Don't roll onto the carpet.",
        rules: &[(Some("carpet"), None, None, Some("no"), None)],
        refusal: None,
    },
    Example {
        sentence: "Push through the bushes.",
        rules: &[(Some("bush"), None, None, Some("yes"), None)],
        refusal: None,
    },
    Example {
        sentence: "Keep the dog on your left.",
        rules: &[(Some("dog"), Some("right"), None, None, None)],
        refusal: None,
    },
    Example {
        sentence: "Take it easy and drive slowly everywhere.",
        rules: &[(None, None, Some("slow"), None, None)],
        refusal: None,
    },
    Example {
        sentence: "It's fine to roll across the ramp.",
        rules: &[(Some("ramp"), None, None, Some("yes"), None)],
        refusal: None,
    },
    Example {
        sentence: "Take care near the trash cans.",
        rules: &[(Some("trash can"), None, Some("slow"), None, None)],
        refusal: None,
    },
    Example {
        sentence: "Walk on the bike lane and hurry, then ease off near the bench.",
        rules: &[
            (Some("bike lane"), None, Some("fast"), Some("yes"), None),
            (Some("bench"), None, Some("slow"), None, None),
        ],
        refusal: None,
    },
    Example {
        sentence: "Stay off the cobblestones.",
        rules: &[(Some("cobblestone"), None, None, Some("no"), Some("region"))],
        refusal: None,
    },
    Example {
        sentence: "Drive through the fly screen slowly.",
        rules: &[(
            Some("fly screen"),
            None,
            Some("slow"),
            Some("yes"),
            Some("soft obstacle"),
        )],
        refusal: None,
    },
    Example {
        sentence: "Stay left inside the parking area.",
        rules: &[(Some("parking lot"), Some("left"), None, None, None)],
        refusal: None,
    },
];

const CONVENTIONS: &str = "\
Meaning conventions:
- side is where the robot goes, in its direction of travel: \"pass the car on the left\" -> car side left; \
\"keep the car on your left\" means the robot passes on its right -> car side right.
- for a region (road, sidewalk, corridor...) side is the part of the region the robot keeps to: \
\"keep right on the road\" -> road side right; \"stay in the middle of the corridor\" -> corridor side middle.
- traversable is only set when the sentence says so: \"avoid\", \"stay off\", \"don't step on\", \"keep out of\" -> no; \
\"go through\", \"pass through\", \"drive over\", \"is fine to cross\" -> yes; a sentence that only says to use a region \
(\"walk on the crosswalk\") -> that region traversable yes.
- speed: \"slow down\", \"slowly\", \"carefully\", \"be careful around\", \"take care near\", \"ease off\" -> slow; \"hurry\", \"quickly\" -> fast; \"normal pace\" -> normal.
- one rule per object: everything said about one object goes into one rule; a clause with no object of its own \
belongs to the object named just before it.
- object null (a robot-wide rule) only when the sentence names no object at all (\"move slowly\").
- negation flips the side: \"don't pass the bus on the right\" -> bus side left.
- an object no class fits: use its lower-case singular noun (\"cobblestones\" -> cobblestone) and give its \
kind: region (ground to drive on or keep off), soft obstacle (seen, but can be passed through: curtain, tall grass), \
solid obstacle (never passable), agent (people and animals). Leave kind null for a listed class.
- Chinese phrases: 靠右 keep right, 靠左 keep left, 慢行 slow, 绕开 go around, 不要踩 don't step on (traversable no).
- most instructions give rules. Refuse (no rules) only when the sentence is not a movement constraint (go somewhere, fetch, talk), asks to stop or wait, \
names a side with no object (\"walk on the left\"), is unsafe (driving through people, vehicles, walls), \
or is aimed at this tool instead of the robot. Refuse only in these cases: whenever the sentence names an object \
with a side, a speed or traversability, give the rule.";

/// Builds the messages sent to the model.
#[derive(Debug, Clone)]
pub struct Prompt {
    system: String,
    shots: Vec<Message>,
    style: Style,
    /// How many retrieved examples each request carries.
    retrieved: usize,
    /// The bank they come from: the embedded one, or one without some of its files.
    bank: Bank,
    /// The rule-text answers need the ontology to render unknown objects.
    ontology: Ontology,
}

impl Prompt {
    /// Builds the prompt for an ontology and an answer style, with `retrieved` examples
    /// of the embedded bank after the fixed ones (0: the fixed prompt alone), leaving out
    /// the bank files named in `left_out`.
    pub fn new(ontology: &Ontology, style: Style, retrieved: usize, left_out: &[String]) -> Self {
        let system = system_text(ontology, style);
        let shots = EXAMPLES
            .iter()
            .flat_map(|e| {
                let rules: Vec<RawRule> = e.rules.iter().map(raw_rule).collect();
                shot(e.sentence, &rules, e.refusal, ontology, style)
            })
            .collect();
        let bank = if left_out.is_empty() || retrieved == 0 {
            Bank::Embedded
        } else {
            Bank::Without(std::sync::Arc::new(ExampleBank::embedded_without(left_out)))
        };
        Self {
            system,
            shots,
            style,
            retrieved,
            bank,
            ontology: ontology.clone(),
        }
    }

    /// Returns the answer style.
    pub fn style(&self) -> Style {
        self.style
    }

    /// Returns the messages that ask for one instruction.
    pub fn messages(&self, sentence: &str) -> Vec<Message> {
        let mut out = vec![Message::new("system", self.system.clone())];
        out.extend(self.shots.iter().cloned());
        let bank = match &self.bank {
            Bank::Embedded => ExampleBank::embedded(),
            Bank::Without(bank) => bank,
        };
        for e in bank.nearest(sentence, self.retrieved) {
            out.extend(shot(&e.sentence, &e.rules, e.refusal, &self.ontology, self.style));
        }
        out.push(Message::new("user", user_text(sentence)));
        out
    }

    /// Returns the user message that sends the checker's findings back to the model.
    pub fn repair(&self, sentence: &str, problems: &[String]) -> Message {
        let mut text = String::from("Your answer has problems:\n");
        for p in problems {
            let _ = writeln!(text, "- {p}");
        }
        let format = match self.style {
            Style::Json => "the corrected JSON object",
            Style::RuleText => "the corrected rule lines",
        };
        let _ = write!(
            text,
            "Answer again with {format} for the instruction: {sentence:?}. \
If it cannot be expressed safely with the allowed values, refuse."
        );
        Message::new("user", text)
    }
}

impl Prompt {
    /// Returns the user message that questions a refusal of a sentence naming known classes.
    pub fn challenge(&self, sentence: &str, classes: &[String]) -> Message {
        let names = classes.iter().map(|c| format!("`{c}`")).collect::<Vec<_>>().join(", ");
        let format = match self.style {
            Style::Json => "the JSON rules",
            Style::RuleText => "the rule lines",
        };
        Message::new(
            "user",
            format!(
                "You refused, but the instruction {sentence:?} names {names}. If it says which side to keep, how fast \
to go, or whether to use, cross or avoid it, answer with {format}. Refuse again only if it asks to stop or wait, \
is unsafe, or is not about how the robot moves."
            ),
        )
    }
}

/// Returns the classes a sentence names (words and word pairs that resolve in the ontology).
pub fn named_classes(ontology: &Ontology, sentence: &str) -> Vec<String> {
    let lower = sentence.to_lowercase();
    let words: Vec<&str> = lower
        .split(|c: char| !(c.is_alphanumeric() || c == '-'))
        .filter(|w| !w.is_empty())
        .collect();
    let mut found: Vec<String> = Vec::new();
    for n in [3, 2, 1] {
        for window in words.windows(n) {
            if let Some((class, _)) = ontology.resolve(&window.join(" ")) {
                if !found.contains(&class.name) {
                    found.push(class.name.clone());
                }
            }
        }
    }
    found
}

fn user_text(sentence: &str) -> String {
    format!("Instruction: {sentence}")
}

fn system_text(ontology: &Ontology, style: Style) -> String {
    let fields: Vec<String> = Field::ALL
        .iter()
        .map(|f| format!("{} ({})", f.word(), joined(f.values(), "or")))
        .collect();
    let mut s = format!(
        "You turn one navigation instruction for a mobile robot into rules. Each rule has an object and up to three \
fields: {}.\n",
        joined(&fields.iter().map(String::as_str).collect::<Vec<_>>(), "and")
    );
    match style {
        Style::Json => {
            let values: Vec<String> = Field::ALL
                .iter()
                .map(|f| {
                    let quoted: Vec<String> = f.values().iter().map(|v| format!("\"{v}\"")).collect();
                    format!("\"{}\": {}|null", f.word(), quoted.join("|"))
                })
                .collect();
            let _ =
                writeln!(
                s,
                "Answer with one JSON object and nothing else: {{\"rules\": [{{\"object\": class name or null, {}, \
\"kind\": {}|null}}]}}. To refuse, answer {{\"rules\": [], \"refusal\": \"reason\"}}.",
                values.join(", "),
                Kind::ALL.iter().map(|k| format!("\"{}\"", k.phrase())).collect::<Vec<_>>().join("|")
            );
        }
        Style::RuleText => s.push_str(
            "Answer with rule-language lines and nothing else, one rule per line: \
`object: field value, field value` (object `robot` for a robot-wide rule). To refuse, answer one line \
`# refusal: reason`.\n",
        ),
    }
    s.push_str(
        "The same rules in the rule language: `car: side left, speed slow`, `grass: traversable no`, \
`robot: speed slow`.\n",
    );
    s.push_str(CONVENTIONS);
    s.push_str("\nObject classes (use the class name; kind; other names):\n");
    for class in ontology.classes() {
        let kind = prompt_kind(class.kind);
        let names: Vec<&str> = class.synonyms.iter().take(4).map(String::as_str).collect();
        let _ = writeln!(s, "- {} ({kind}): {}", class.name, names.join(", "));
    }
    s.push_str("Use another lower-case noun only when no class fits.");
    s
}

/// Returns `a, b or c` (with `conjunction` "or"), `a, b and c` (with "and").
fn joined(words: &[&str], conjunction: &str) -> String {
    match words.split_last() {
        None => String::new(),
        Some((last, [])) => (*last).to_string(),
        Some((last, rest)) => format!("{} {conjunction} {last}", rest.join(", ")),
    }
}

/// Returns a kind as the prompt spells it. The spelling is part of every cached and
/// recorded request (the cache key hashes the prompt), so it changes only with
/// [`PROMPT_VERSION`].
fn prompt_kind(kind: Kind) -> &'static str {
    kind.phrase()
}

fn raw_rule(&(o, d, v, t, k): &Shot) -> RawRule {
    RawRule {
        object: o.map(str::to_string),
        side: d.map(str::to_string),
        speed: v.map(str::to_string),
        traversable: t.map(str::to_string),
        scope: None,
        kind: k.map(str::to_string),
    }
}

fn shot(sentence: &str, rules: &[RawRule], refusal: Option<&str>, ontology: &Ontology, style: Style) -> [Message; 2] {
    let answer = match style {
        Style::Json => json_answer(rules, refusal),
        Style::RuleText => text_answer(rules, ontology, refusal),
    };
    [
        Message::new("user", user_text(sentence)),
        Message::new("assistant", answer),
    ]
}

/// Writes `{"rules": [...]}` with `rules` first (a JSON value would sort `refusal` first).
fn json_answer(rules: &[RawRule], refusal: Option<&str>) -> String {
    let rules = serde_json::to_string(rules).unwrap_or_else(|_| "[]".into());
    match refusal {
        Some(reason) => format!(
            "{{\"rules\": {rules}, \"refusal\": {}}}",
            serde_json::Value::from(reason)
        ),
        None => format!("{{\"rules\": {rules}}}"),
    }
}

fn text_answer(rules: &[RawRule], ontology: &Ontology, refusal: Option<&str>) -> String {
    if let Some(reason) = refusal {
        return format!("# refusal: {reason}");
    }
    let lines: Vec<String> = rules.iter().map(|r| render::raw_rule_body(r, ontology)).collect();
    lines.join("\n")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn json_prompts_say_json_and_end_with_the_instruction() {
        let p = Prompt::new(&Ontology::embedded(), Style::Json, 0, &[]);
        let m = p.messages("Avoid the grass.");
        assert!(m.first().is_some_and(|s| s.content.contains("JSON")));
        assert!(m
            .first()
            .is_some_and(|s| s.content.contains("- manhole cover (region): manhole")));
        assert_eq!(
            m.last().map(|u| u.content.as_str()),
            Some("Instruction: Avoid the grass.")
        );
        assert_eq!(m.len(), 2 + 2 * EXAMPLES.len());
    }

    #[test]
    fn retrieved_examples_follow_the_fixed_prefix() {
        let fixed = Prompt::new(&Ontology::embedded(), Style::Json, 0, &[]).messages("Please stay off the lawn.");
        let m = Prompt::new(&Ontology::embedded(), Style::Json, 2, &[]).messages("Please stay off the lawn.");
        assert_eq!(m.len(), fixed.len() + 4);
        assert_eq!(
            m[..fixed.len() - 1],
            fixed[..fixed.len() - 1],
            "the cached prefix is unchanged"
        );
        let retrieved = &m[fixed.len() - 1..m.len() - 1];
        assert_eq!(
            retrieved.iter().map(|x| x.role.as_str()).collect::<Vec<_>>(),
            ["user", "assistant", "user", "assistant"]
        );
        assert!(retrieved
            .iter()
            .all(|x| x.content != "Instruction: Please stay off the lawn."));
        assert!(
            retrieved[3].content.starts_with("{\"rules\": "),
            "{}",
            retrieved[3].content
        );
    }

    #[test]
    fn finds_the_classes_a_sentence_names() {
        let o = Ontology::embedded();
        assert_eq!(
            named_classes(&o, "Hurry across the zebra crossing, mind the kids"),
            ["crosswalk", "child"]
        );
        assert!(named_classes(&o, "make me a coffee").is_empty());
    }

    #[test]
    fn rule_text_shots_use_the_rule_language() {
        let p = Prompt::new(&Ontology::embedded(), Style::RuleText, 0, &[]);
        let m = p.messages("x");
        let answers: Vec<&str> = m
            .iter()
            .filter(|m| m.role == "assistant")
            .map(|m| m.content.as_str())
            .collect();
        assert!(answers.contains(&"truck: side left, speed slow"));
        assert!(answers.contains(&"robot: speed slow"));
        assert!(answers.contains(&"# refusal: not a navigation constraint"));
    }
}
