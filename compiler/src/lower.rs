//! Lowering: a checked rule file to the runtime's layer program.
//!
//! Per object class (sorted by name) it writes the semantic operation (stated or
//! inferred traversability), the directional operation (side, the boundary costs of
//! the paper's table, alpha, mode and when the box is enlarged) and the velocity
//! operation (speed class, layer value and target speed), each with the origin of
//! the rule that set it and the offline rules an online one overrides. Only ordered
//! maps are used, so identical input gives byte-identical output.

use crate::check::fxhash::{map_with_capacity, FxHashMap};
use crate::check::overrides::{effective, Effective};
use crate::model::{Checked, CheckedRule, Context, FieldKind, FieldValue, Source, TargetRef};
use crate::ontology::{Class, Ontology};
use runtime::gradient::{boundary_costs, floor_u8};
use runtime::program::{
    DirectionalOp, Enlarge, ObjectKind, ObjectRule, Origin, Params, RobotRule, SemanticOp, Side, Speed, VelocityOp,
    Vocabulary, VocabularyEntry, PROGRAM_FORMAT, PROGRAM_VERSION,
};
use runtime::Program;
use std::collections::BTreeMap;

type EffectiveMap<'a> = FxHashMap<(Option<&'a str>, FieldKind), Effective>;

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
        params: &params,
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
fn classes(rules: &[CheckedRule]) -> BTreeMap<&str, ObjectKind> {
    let mut named: Vec<(&str, usize, ObjectKind)> = rules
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

/// Builds the vocabulary: one entry per class with its prompt and every label that names it.
pub fn vocabulary(classes: &BTreeMap<&str, ObjectKind>, ontology: &Ontology) -> Vocabulary {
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
        .map(|(name, kind)| {
            let (class, mut labels) = found.remove(name).unwrap_or_default();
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
            }
        })
        .collect();
    let prompt = entries.iter().map(|e| e.prompt.as_str()).collect::<Vec<_>>().join(" ");
    Vocabulary {
        prompt,
        classes: entries,
    }
}

struct Lowerer<'a> {
    rules: &'a [CheckedRule],
    source: &'a Source,
    params: &'a Params,
    eff: &'a EffectiveMap<'a>,
}

impl Lowerer<'_> {
    fn object(&self, class: &str, kind: ObjectKind) -> ObjectRule {
        let traversable = self.get(Some(class), FieldKind::Traversable);
        let stated = traversable.as_ref().and_then(|(v, _)| match v {
            FieldValue::Traversable(t) => Some(*t),
            _ => None,
        });
        let semantic = match (stated, traversable) {
            (Some(value), Some((_, origin))) => SemanticOp::Stated { value, origin },
            _ => SemanticOp::Infer,
        };
        ObjectRule {
            class: class.to_string(),
            kind,
            semantic,
            directional: self.directional(class, stated),
            velocity: self.velocity(Some(class)),
        }
    }

    fn directional(&self, class: &str, stated: Option<bool>) -> Option<DirectionalOp> {
        let (FieldValue::Side(side), origin) = self.get(Some(class), FieldKind::Side)? else {
            return None;
        };
        let enlarge = match stated {
            Some(false) => Enlarge::Always,
            Some(true) => Enlarge::Never,
            None => Enlarge::IfNonTraversable,
        };
        Some(DirectionalOp::new(side, self.params, enlarge, origin))
    }

    fn velocity(&self, class: Option<&str>) -> Option<VelocityOp> {
        let (FieldValue::Speed(speed), origin) = self.get(class, FieldKind::Speed)? else {
            return None;
        };
        Some(VelocityOp {
            speed,
            cost: velocity_cost(speed, self.params),
            target_mps: target_speed(speed, self.params),
            origin,
        })
    }

    /// Returns the effective value of a field with its origin.
    fn get(&self, class: Option<&str>, field: FieldKind) -> Option<(FieldValue, Origin)> {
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

/// Returns the velocity-layer value of a speed class: `c_min`, `floor(mid)` or `c_max`.
pub fn velocity_cost(speed: Speed, params: &Params) -> u8 {
    match speed {
        Speed::Slow => floor_u8(params.c_min),
        Speed::Normal => floor_u8((params.c_min + params.c_max) / 2.0),
        Speed::Fast => floor_u8(params.c_max),
    }
}

/// Returns the target speed of a speed class in m/s.
pub fn target_speed(speed: Speed, params: &Params) -> f64 {
    match speed {
        Speed::Slow => params.speed_slow_mps,
        Speed::Normal => params.speed_normal_mps,
        Speed::Fast => params.speed_fast_mps,
    }
}

/// Returns the side's boundary costs `(c1, c2, c3)` for the parameters (the paper's table).
pub fn side_costs(side: Side, params: &Params) -> (f64, f64, f64) {
    boundary_costs(side, params.c_min, params.c_max)
}
