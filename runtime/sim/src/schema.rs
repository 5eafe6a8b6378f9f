//! The scenario format's JSON Schema, generated from [`crate::scenario::Scenario`].

/// The JSON Schema of scenario files, pretty-printed with a final newline.
pub fn scenario_schema() -> String {
    let schema = schemars::schema_for!(crate::scenario::Scenario);
    let mut text = serde_json::to_string_pretty(&schema).unwrap_or_default();
    text.push('\n');
    text
}
