//! The closed sets of the rule language and the layer program.

use crate::word::Word;
use crate::word_enum;

word_enum! {
    /// Side of an object the robot keeps to, in its direction of travel.
    pub enum Side: "side" {
        /// Keep to the left.
        Left = "left",
        /// Keep to the right.
        Right = "right",
        /// Keep to the middle.
        Middle = "middle",
    }
}

word_enum! {
    /// A speed class; each has a target speed parameter (`speed.slow`, ...).
    pub enum Speed: "speed" {
        /// The slow target speed; `c_min` in the velocity layer.
        Slow = "slow",
        /// The normal target speed; `floor(mid)` in the velocity layer.
        Normal = "normal",
        /// The fast target speed; `c_max` in the velocity layer.
        Fast = "fast",
    }
}

word_enum! {
    /// Whether an object may be driven through.
    pub enum Traversable: "traversability" {
        /// The robot may pass through it (only soft obstacles and regions).
        Yes = "yes",
        /// The robot keeps off it.
        No = "no",
    }
}

word_enum! {
    /// Whether a rule holds for the whole task or only in the current situation.
    pub enum Scope: "scope" {
        /// Holds for the whole task (the default).
        Offline = "offline",
        /// Situational; overrides offline rules on the same object and field.
        Online = "online",
    }
}

word_enum! {
    /// Which reading of the paper the layers follow (see the costmap conventions).
    pub enum Mode: "mode" {
        /// The project's safe reading of the costmap conventions.
        Default = "default",
        /// The paper's equations to the letter (an experiment mode).
        Paper = "paper",
    }
}

word_enum! {
    /// The kind of an object class, which decides what rules may say about it.
    pub enum Kind: "kind" {
        /// Ground the robot drives on or keeps off (road, grass); LiDAR sees it as free.
        Region = "region",
        /// Seen by LiDAR but passable by the robot (curtain, tall grass).
        SoftObstacle = "soft_obstacle",
        /// Never passable (car, wall).
        SolidObstacle = "solid_obstacle",
        /// A moving being (pedestrian, cyclist).
        Agent = "agent",
    }
}

word_enum! {
    /// A field of a rule: the three optional parts of the paper's tuple.
    pub enum Field: "field" {
        /// `side left|right|middle`.
        Side = "side",
        /// `speed slow|normal|fast`.
        Speed = "speed",
        /// `traversable yes|no`.
        Traversable = "traversable",
    }
}

// `word_enum!` declares the variants, so `#[default]` cannot mark one.
#[allow(clippy::derivable_impls)]
impl Default for Scope {
    fn default() -> Self {
        Self::Offline
    }
}

#[allow(clippy::derivable_impls)]
impl Default for Mode {
    fn default() -> Self {
        Self::Default
    }
}

/// What a speed class means: where its velocity-layer value lies and which parameter
/// holds its target speed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SpeedClass {
    /// The class.
    pub speed: Speed,
    /// Its velocity-layer value as a fraction of the way from `c_min` (0) to `c_max` (1).
    pub position: f64,
    /// The parameter (in the parameter table) that holds its target speed.
    pub target: &'static str,
}

/// Every speed class, slowest first. Adding a class is a variant of [`Speed`], its row
/// here and its target-speed entry in the parameter table; the velocity layer, the
/// limiter, `explain` and the summaries read them.
pub static SPEED_CLASSES: &[SpeedClass] = &[
    SpeedClass {
        speed: Speed::Slow,
        position: 0.0,
        target: "speed.slow",
    },
    SpeedClass {
        speed: Speed::Normal,
        position: 0.5,
        target: "speed.normal",
    },
    SpeedClass {
        speed: Speed::Fast,
        position: 1.0,
        target: "speed.fast",
    },
];

impl Speed {
    /// Returns the class's row of [`SPEED_CLASSES`] (a test checks every class has one).
    pub fn class(self) -> &'static SpeedClass {
        let row = SPEED_CLASSES.iter().find(|c| c.speed == self);
        row.unwrap_or(&SPEED_CLASSES[0])
    }
}

impl Traversable {
    /// Returns the value as a boolean (`yes` is `true`).
    pub fn as_bool(self) -> bool {
        self == Self::Yes
    }

    /// Returns the value of a boolean.
    pub fn from_bool(value: bool) -> Self {
        if value {
            Self::Yes
        } else {
            Self::No
        }
    }
}

impl Kind {
    /// Returns the kind in prose: `soft obstacle`.
    pub fn phrase(self) -> &'static str {
        match self {
            Self::Region => "region",
            Self::SoftObstacle => "soft obstacle",
            Self::SolidObstacle => "solid obstacle",
            Self::Agent => "agent",
        }
    }

    /// Returns the kind in prose with its article: `a soft obstacle`, `an agent`.
    pub fn noun(self) -> &'static str {
        match self {
            Self::Region => "a region",
            Self::SoftObstacle => "a soft obstacle",
            Self::SolidObstacle => "a solid obstacle",
            Self::Agent => "an agent",
        }
    }

    /// Returns the kind a word or phrase names: `soft_obstacle`, `soft obstacle` or `Soft-Obstacle`.
    pub fn from_phrase(text: &str) -> Option<Self> {
        let folded = crate::fold(text);
        Self::ALL.iter().copied().find(|k| k.phrase() == folded)
    }

    /// Returns whether the kind is lethal whatever LiDAR saw: solid obstacles and agents
    /// are never inferred traversable in the default mode.
    pub fn is_solid(self) -> bool {
        matches!(self, Self::SolidObstacle | Self::Agent)
    }
}

impl Field {
    /// Returns the words the field accepts.
    pub fn values(self) -> &'static [&'static str] {
        match self {
            Self::Side => Side::WORDS,
            Self::Speed => Speed::WORDS,
            Self::Traversable => Traversable::WORDS,
        }
    }

    /// Returns the noun of one value of the field (`side`, `speed`, `traversability`).
    pub fn noun(self) -> &'static str {
        match self {
            Self::Side => Side::NOUN,
            Self::Speed => Speed::NOUN,
            Self::Traversable => Traversable::NOUN,
        }
    }

    /// Returns an example value of the field, for help text.
    pub fn example(self) -> &'static str {
        match self {
            Self::Side => Side::Left.word(),
            Self::Speed => Speed::Slow.word(),
            Self::Traversable => Traversable::No.word(),
        }
    }
}

/// A typed field value.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum FieldValue {
    /// A side.
    Side(Side),
    /// A speed class.
    Speed(Speed),
    /// A traversability.
    Traversable(Traversable),
}

impl FieldValue {
    /// Parses a value word for a field.
    pub fn parse(field: Field, word: &str) -> Option<Self> {
        match field {
            Field::Side => Side::from_word(word).map(Self::Side),
            Field::Speed => Speed::from_word(word).map(Self::Speed),
            Field::Traversable => Traversable::from_word(word).map(Self::Traversable),
        }
    }

    /// Returns the value for any field whose words include `word`.
    pub fn any(word: &str) -> Option<Self> {
        Field::ALL.iter().find_map(|f| Self::parse(*f, word))
    }

    /// Returns the field this value belongs to.
    pub fn field(self) -> Field {
        match self {
            Self::Side(_) => Field::Side,
            Self::Speed(_) => Field::Speed,
            Self::Traversable(_) => Field::Traversable,
        }
    }

    /// Returns the value's word as written in a rule.
    pub fn word(self) -> &'static str {
        match self {
            Self::Side(v) => v.word(),
            Self::Speed(v) => v.word(),
            Self::Traversable(v) => v.word(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn words_round_trip_through_text_and_serde() {
        fn check<T: Word + std::str::FromStr + serde::Serialize + serde::de::DeserializeOwned>() {
            assert_eq!(T::ALL.len(), T::WORDS.len());
            for (value, word) in T::ALL.iter().zip(T::WORDS) {
                assert_eq!(value.word(), *word);
                assert_eq!(T::from_word(word), Some(*value));
                assert!(!value.doc().is_empty() && !value.doc().starts_with(' '));
                let json = serde_json::to_string(value).unwrap();
                assert_eq!(json, format!("\"{word}\""));
                assert_eq!(serde_json::from_str::<T>(&json).unwrap(), *value);
            }
            assert!(serde_json::from_str::<T>("\"nonsense\"").is_err());
        }
        check::<Side>();
        check::<Speed>();
        check::<Traversable>();
        check::<Scope>();
        check::<Mode>();
        check::<Kind>();
        check::<Field>();
    }

    #[test]
    fn unknown_words_say_what_is_allowed_and_suggest() {
        let e = "lfet".parse::<Side>().unwrap_err().to_string();
        assert_eq!(
            e,
            "unknown side `lfet`: expected `left`, `right` or `middle` (did you mean `left`?)"
        );
        let e = serde_json::from_str::<Mode>("\"papr\"").unwrap_err().to_string();
        assert!(e.contains("unknown variant `papr`") && e.contains("default"), "{e}");
    }

    #[test]
    fn field_values_parse_per_field() {
        assert_eq!(
            FieldValue::parse(Field::Side, "left"),
            Some(FieldValue::Side(Side::Left))
        );
        assert_eq!(FieldValue::parse(Field::Side, "fast"), None);
        assert_eq!(FieldValue::any("fast"), Some(FieldValue::Speed(Speed::Fast)));
        assert_eq!(FieldValue::any("no").map(FieldValue::field), Some(Field::Traversable));
        assert_eq!(Field::Speed.values(), &["slow", "normal", "fast"]);
        for field in Field::ALL {
            assert!(FieldValue::parse(*field, field.example()).is_some());
        }
    }

    #[test]
    fn every_speed_class_has_its_row_and_a_target_parameter() {
        for &speed in Speed::ALL {
            let class = speed.class();
            assert_eq!(class.speed, speed);
            assert!((0.0..=1.0).contains(&class.position));
            let spec = crate::params::lookup(class.target).expect("target parameter");
            assert_eq!(spec.quantity, crate::params::Quantity::Speed);
        }
        let positions: Vec<f64> = SPEED_CLASSES.iter().map(|c| c.position).collect();
        assert!(positions.windows(2).all(|w| w[0] < w[1]), "slowest first");
        assert_eq!(SPEED_CLASSES.len(), Speed::ALL.len());
    }

    #[test]
    fn kinds_read_as_words_or_phrases() {
        assert_eq!(Kind::from_phrase("soft obstacle"), Some(Kind::SoftObstacle));
        assert_eq!(Kind::from_phrase("Solid_Obstacle"), Some(Kind::SolidObstacle));
        assert_eq!(Kind::from_phrase("agent"), Some(Kind::Agent));
        assert_eq!(Kind::from_phrase("obstacle"), None);
        assert!(Kind::Agent.is_solid() && !Kind::SoftObstacle.is_solid());
    }
}
