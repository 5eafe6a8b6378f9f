//! Lowering: a checked rule file to the runtime's layer program.
//!
//! Per object class (sorted by name) it writes the facts: the semantic operation
//! (stated or inferred traversability), the side of the directional operation and the
//! speed class of the velocity operation, each with the origin of the rule that set it
//! and the offline rules an online one overrides. Costs and target speeds are not
//! stored: the runtime derives them from the parameters (`runtime::gradient`,
//! `runtime::velocity`), and `explain` calls the same functions. Only ordered maps are
//! used, so identical input gives byte-identical output.

use crate::check::fxhash::{map_with_capacity, FxHashMap};
use crate::check::overrides::{effective, Effective};
use crate::model::{Checked, CheckedRule, Context, Field, FieldValue, Source, TargetRef};
use crate::ontology::{Class, Ontology};
use runtime::program::{
    DirectionalOp, Kind, ObjectRule, Origin, RobotRule, SemanticOp, VelocityOp, Vocabulary, VocabularyEntry,
    PROGRAM_FORMAT, PROGRAM_VERSION,
};
use runtime::Program;
use std::collections::BTreeMap;

type EffectiveMap<'a> = FxHashMap<(Option<&'a str>, Field), Effective>;

/// Lowers a checked file to a layer program (call it only when the check found no error).
pub fn lower(checked: &Checked, source: &Source, ctx: &Context) -> Program {
    let mut params = checked.params.clone();
    if let Some(mode) = ctx.options.mode {
        params.mode = mode;
    }
    let classes = classes(&checked.rules);
    let eff = effective(&checked.rules);
    let lowerer = Lowerer {
        rules: &checked.rules,
        source,
        eff: &eff,
    };
    let objects = classes.iter().map(|(name, kind)| lowerer.object(name, *kind)).collect();
    let robot = RobotRule {
        velocity: lowerer.velocity(None),
    };
    Program {
        format: PROGRAM_FORMAT.to_string(),
        version: PROGRAM_VERSION,
        vocabulary: vocabulary(&classes, &ctx.ontology),
        params,
        objects,
        robot,
    }
}

/// Returns every class a rule names, sorted, with its kind (from its first rule).
fn classes(rules: &[CheckedRule]) -> BTreeMap<&str, Kind> {
    let mut named: Vec<(&str, usize, Kind)> = rules
        .iter()
        .enumerate()
        .filter_map(|(i, rule)| match &rule.target {
            TargetRef::Class { name, kind, .. } => Some((name.as_str(), i, *kind)),
            TargetRef::Robot => None,
        })
        .collect();
    named.sort_unstable_by(|a, b| (a.0, a.1).cmp(&(b.0, b.1)));
    named.dedup_by(|later, first| later.0 == first.0);
    named.into_iter().map(|(name, _, kind)| (name, kind)).collect()
}

/// Builds the vocabulary: every class of the ontology and every class a rule names, each
/// with its kind, its prompt and every label that names it. A detector may report any of
/// them: a solid obstacle or agent no rule names is still lethal, a region or soft obstacle
/// no rule names has no effect, and both are reported as known classes, not unknown
/// labels. The prompt asks for the classes rules name or the file declares, and for people
/// (`vocab::people`), whatever the rules say.
pub fn vocabulary(named: &BTreeMap<&str, Kind>, ontology: &Ontology) -> Vocabulary {
    let mut classes: BTreeMap<&str, (Kind, bool)> = named.iter().map(|(n, k)| (*n, (*k, true))).collect();
    for class in ontology.classes() {
        classes.entry(class.name.as_str()).or_insert((class.kind, false));
    }
    let mut found: FxHashMap<&str, (Option<&Class>, Vec<String>)> = map_with_capacity(classes.len());
    for name in classes.keys() {
        found.insert(name, (None, Vec::new()));
    }
    for (form, class, _) in ontology.forms() {
        if let Some((known, labels)) = found.get_mut(class.name.as_str()) {
            *known = Some(class);
            labels.push(form.to_string());
        }
    }
    let entries: Vec<VocabularyEntry> = classes
        .iter()
        .map(|(name, (kind, named))| {
            // `found` got an entry for every class above.
            let (class, mut labels) = found.remove(name).unwrap_or((None, Vec::new()));
            labels.sort_unstable();
            VocabularyEntry {
                name: name.to_string(),
                kind: *kind,
                prompt: class.map_or_else(|| format!("{name}."), |c| c.prompt.clone()),
                labels: if labels.is_empty() {
                    vec![name.to_string()]
                } else {
                    labels
                },
                named: *named,
            }
        })
        .collect();
    let declared = |e: &VocabularyEntry| ontology.class(&e.name).is_some_and(|c| c.declared || c.reprompted);
    Vocabulary {
        prompt: grounding_prompt(&entries, declared),
        classes: entries,
    }
}

/// Returns the prompts of the classes rules name or the file declares, then those of the
/// people always asked for.
fn grounding_prompt(entries: &[VocabularyEntry], declared: impl Fn(&VocabularyEntry) -> bool) -> String {
    let mut prompts: Vec<&str> = entries
        .iter()
        .filter(|e| e.named || declared(e))
        .map(|e| e.prompt.as_str())
        .collect();
    let people = vocab::people::PEOPLE.iter().filter(|p| p.always_prompted);
    for person in people {
        let prompt = entries
            .iter()
            .find(|e| e.name == person.name)
            .map_or(person.prompt, |e| e.prompt.as_str());
        if !prompts.contains(&prompt) {
            prompts.push(prompt);
        }
    }
    prompts.join(" ")
}

struct Lowerer<'a> {
    rules: &'a [CheckedRule],
    source: &'a Source,
    eff: &'a EffectiveMap<'a>,
}

impl Lowerer<'_> {
    fn object(&self, class: &str, kind: Kind) -> ObjectRule {
        let traversable = self.get(Some(class), Field::Traversable);
        let semantic = match traversable {
            Some((FieldValue::Traversable(value), origin)) => SemanticOp::Stated {
                value: value.as_bool(),
                origin,
            },
            _ => SemanticOp::Infer,
        };
        ObjectRule {
            class: class.to_string(),
            kind,
            semantic,
            directional: self.directional(class),
            velocity: self.velocity(Some(class)),
        }
    }

    fn directional(&self, class: &str) -> Option<DirectionalOp> {
        let (FieldValue::Side(side), origin) = self.get(Some(class), Field::Side)? else {
            return None;
        };
        Some(DirectionalOp { side, origin })
    }

    fn velocity(&self, class: Option<&str>) -> Option<VelocityOp> {
        let (FieldValue::Speed(speed), origin) = self.get(class, Field::Speed)? else {
            return None;
        };
        Some(VelocityOp { speed, origin })
    }

    /// Returns the effective value of a field with its origin.
    fn get(&self, class: Option<&str>, field: Field) -> Option<(FieldValue, Origin)> {
        let e = self.eff.get(&(class, field))?;
        let mut origin = self.origin(e.rule)?;
        origin.overrides = e.overrides.iter().filter_map(|i| self.origin(*i)).collect();
        Some((e.value, origin))
    }

    fn origin(&self, rule: usize) -> Option<Origin> {
        let r = self.rules.get(rule)?;
        Some(Origin {
            scope: r.scope,
            file: self.source.name.clone(),
            line: r.line,
            rule: r.text.clone(),
            sentence: r.provenance.clone(),
            overrides: Vec::new(),
        })
    }
}
