//! The units of the rule language and what they measure.

use crate::word_enum;

word_enum! {
    /// A unit the language knows.
    pub enum Unit: "unit" {
        /// Metres.
        Metre = "m",
        /// Centimetres.
        Centimetre = "cm",
        /// Millimetres.
        Millimetre = "mm",
        /// Metres per second.
        MetrePerSecond = "m/s",
        /// Kilometres per hour.
        KilometrePerHour = "km/h",
        /// Centimetres per second.
        CentimetrePerSecond = "cm/s",
    }
}

/// What a unit measures.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Dimension {
    /// Metres, centimetres, millimetres.
    Length,
    /// Metres, kilometres or centimetres per time.
    Speed,
}

impl Dimension {
    /// Returns the SI unit of the dimension.
    pub fn si(self) -> Unit {
        match self {
            Self::Length => Unit::Metre,
            Self::Speed => Unit::MetrePerSecond,
        }
    }

    /// Returns the units of the dimension.
    pub fn units(self) -> impl Iterator<Item = Unit> {
        Unit::ALL.iter().copied().filter(move |u| u.dimension() == self)
    }

    /// Returns the dimension in prose, with its article: `a length`, `a speed`.
    pub fn noun(self) -> &'static str {
        match self {
            Self::Length => "a length",
            Self::Speed => "a speed",
        }
    }
}

impl Unit {
    /// Returns the unit written as `text` (exactly, as in the grammar), if any.
    pub fn parse(text: &str) -> Option<Unit> {
        Unit::from_word(text)
    }

    /// Returns the unit as it is written.
    pub fn as_str(self) -> &'static str {
        self.word()
    }

    /// Returns what the unit measures.
    pub fn dimension(self) -> Dimension {
        match self {
            Unit::Metre | Unit::Centimetre | Unit::Millimetre => Dimension::Length,
            Unit::MetrePerSecond | Unit::KilometrePerHour | Unit::CentimetrePerSecond => Dimension::Speed,
        }
    }

    /// Returns `value` in SI units (metres, metres per second), rounded once.
    ///
    /// Scaling goes through a whole number of SI units' fractions, so decimal input stays
    /// decimal: `5.4 km/h` is exactly 1.5 m/s and `35 cm` is 0.35 m, as if written in SI.
    pub fn to_si(self, value: f64) -> f64 {
        match self {
            Unit::Metre | Unit::MetrePerSecond => value,
            Unit::Centimetre | Unit::CentimetrePerSecond => value / 100.0,
            Unit::Millimetre => value / 1000.0,
            // 5.4 km/h is exactly 1.5 m/s this way; dividing by 3.6 gives 1.5000000000000002.
            Unit::KilometrePerHour => value * 1000.0 / 3600.0,
        }
    }

    /// Returns how many of this unit make one metre (or one metre per second).
    pub fn per_si(self) -> f64 {
        match self {
            Unit::Metre | Unit::MetrePerSecond => 1.0,
            Unit::Centimetre | Unit::CentimetrePerSecond => 100.0,
            Unit::Millimetre => 1000.0,
            Unit::KilometrePerHour => 3.6,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn conversions_keep_decimal_values_exact() {
        assert_eq!(Unit::KilometrePerHour.to_si(5.4), 1.5);
        assert_eq!(Unit::KilometrePerHour.to_si(2.88), 0.8);
        assert_eq!(Unit::KilometrePerHour.to_si(3.6), 1.0);
        assert_eq!(Unit::Centimetre.to_si(35.0), 0.35);
        assert_eq!(Unit::Centimetre.to_si(5.0), 0.05);
        assert_eq!(Unit::Centimetre.to_si(50.0), 0.5);
        assert_eq!(Unit::Millimetre.to_si(1.0), 0.001);
        assert_eq!(Unit::Millimetre.to_si(30.0), 0.03);
        assert_eq!(Unit::CentimetrePerSecond.to_si(20.0), 0.2);
        assert_eq!(Unit::Metre.to_si(0.1), 0.1);
        assert_eq!(Unit::Centimetre.to_si(-30.0), -0.3);
        assert!(Unit::Centimetre.to_si(f64::INFINITY).is_infinite());
    }

    #[test]
    fn every_dimension_has_its_si_unit() {
        for d in [Dimension::Length, Dimension::Speed] {
            assert_eq!(d.si().dimension(), d);
            assert_eq!(d.si().per_si(), 1.0);
            assert!(d.units().all(|u| u.dimension() == d));
        }
    }
}
