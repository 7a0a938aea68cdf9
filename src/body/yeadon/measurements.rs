//! A Yeadon measurement file: the 95 measurements (docs/model.md §10.3),
//! read as the `yeadon` package reads them and validated.

use std::path::Path;

use crate::body::BodyError;

/// The 95 measurement names, in the package's order (`Human.measnames`).
pub const MEASUREMENT_NAMES: [&str; 95] = [
    "Ls1L", "Ls2L", "Ls3L", "Ls4L", "Ls5L", "Ls6L", "Ls7L", "Ls8L", "Ls0p", "Ls1p", "Ls2p", "Ls3p",
    "Ls5p", "Ls6p", "Ls7p", "Ls0w", "Ls1w", "Ls2w", "Ls3w", "Ls4w", "Ls4d", "La2L", "La3L", "La4L",
    "La5L", "La6L", "La7L", "La0p", "La1p", "La2p", "La3p", "La4p", "La5p", "La6p", "La7p", "La4w",
    "La5w", "La6w", "La7w", "Lb2L", "Lb3L", "Lb4L", "Lb5L", "Lb6L", "Lb7L", "Lb0p", "Lb1p", "Lb2p",
    "Lb3p", "Lb4p", "Lb5p", "Lb6p", "Lb7p", "Lb4w", "Lb5w", "Lb6w", "Lb7w", "Lj1L", "Lj3L", "Lj4L",
    "Lj5L", "Lj6L", "Lj8L", "Lj9L", "Lj1p", "Lj2p", "Lj3p", "Lj4p", "Lj5p", "Lj6p", "Lj7p", "Lj8p",
    "Lj9p", "Lj8w", "Lj9w", "Lj6d", "Lk1L", "Lk3L", "Lk4L", "Lk5L", "Lk6L", "Lk8L", "Lk9L", "Lk1p",
    "Lk2p", "Lk3p", "Lk4p", "Lk5p", "Lk6p", "Lk7p", "Lk8p", "Lk9p", "Lk8w", "Lk9w", "Lk6d",
];

/// A validated measurement file: the 95 measurements in metres.
#[derive(Debug, Clone, PartialEq)]
pub struct YeadonMeasurements {
    pub(super) file: String,
    conversion_factor: f64,
    pub(super) total_mass_kg: Option<f64>,
    total_mass_written_kg: Option<f64>,
    values_m: [f64; 95],
}

/// The `measurementconversionfactor`s allowed (metres per unit): from
/// tenths of a millimetre to metres.
const CONVERSION_FACTOR: std::ops::RangeInclusive<f64> = 1e-4..=1.0;

/// The longest measurement allowed once converted (m): no length,
/// perimeter or width of a human body comes near it.
const MEASUREMENT_MAX_M: f64 = 3.0;

fn index_of(name: &str) -> Option<usize> {
    MEASUREMENT_NAMES.iter().position(|n| *n == name)
}

impl YeadonMeasurements {
    /// Parses a measurement file's text. `file_label` names the file in
    /// errors. Lines are `key: value` (or `key = value`); `#` starts a
    /// comment. Required: `measurementconversionfactor` (metres per unit of
    /// the file, in [1e-4, 1]) and all 95 measurements (finite, > 0, at most
    /// 3 m once converted); optional:
    /// `totalmass` (kg; used only when > 0, [`yeadon`](super) docs). Unknown and
    /// repeated keys are errors.
    pub fn from_text(text: &str, file_label: &str) -> Result<Self, BodyError> {
        let file = || file_label.to_owned();
        let mut raw: [Option<f64>; 95] = [None; 95];
        let mut conversion: Option<f64> = None;
        let mut total_mass: Option<f64> = None;
        for (i, full_line) in text.lines().enumerate() {
            let line_no = i + 1;
            let line = full_line.split('#').next().unwrap_or("").trim();
            if line.is_empty() {
                continue;
            }
            let Some(split) = line.find([':', '=']) else {
                return Err(BodyError::Syntax {
                    file: file(),
                    line: line_no,
                    text: full_line.to_owned(),
                });
            };
            let key = line[..split].trim();
            let value_text = line[split + 1..].trim();
            let slot: &mut Option<f64> = match key {
                "measurementconversionfactor" => &mut conversion,
                "totalmass" => &mut total_mass,
                _ => match index_of(key) {
                    Some(k) => &mut raw[k],
                    None => {
                        return Err(BodyError::UnknownKey {
                            file: file(),
                            line: line_no,
                            key: key.to_owned(),
                        })
                    }
                },
            };
            if slot.is_some() {
                return Err(BodyError::DuplicateKey {
                    file: file(),
                    line: line_no,
                    key: key.to_owned(),
                });
            }
            let value: f64 = value_text.parse().map_err(|_| BodyError::NotANumber {
                file: file(),
                line: line_no,
                key: key.to_owned(),
                value: value_text.to_owned(),
            })?;
            let bad = |allowed| BodyError::BadValue {
                file: file(),
                key: key.to_owned(),
                value,
                allowed,
            };
            if !value.is_finite() {
                return Err(bad("a finite number"));
            }
            if key == "measurementconversionfactor" && !CONVERSION_FACTOR.contains(&value) {
                return Err(bad("metres per unit of the file, in [0.0001, 1] (1 for metres, 0.01 for centimetres, 0.001 for millimetres)"));
            }
            if key != "totalmass" && value <= 0.0 {
                return Err(bad("a positive length"));
            }
            *slot = Some(value);
        }
        let conversion_factor = conversion.ok_or_else(|| BodyError::MissingKey {
            file: file(),
            key: "measurementconversionfactor".to_owned(),
            allowed: "metres per unit of the file (1 for metres, 0.01 for centimetres)",
        })?;
        let mut values_m = [0.0; 95];
        for (k, v) in raw.iter().enumerate() {
            let value = v.ok_or_else(|| BodyError::MissingKey {
                file: file(),
                key: MEASUREMENT_NAMES[k].to_owned(),
                allowed: "all 95 of Yeadon's measurements are required",
            })?;
            values_m[k] = value * conversion_factor;
            if values_m[k] > MEASUREMENT_MAX_M {
                return Err(BodyError::BadValue {
                    file: file(),
                    key: MEASUREMENT_NAMES[k].to_owned(),
                    value,
                    allowed: "a length of at most 3 m once multiplied by measurementconversionfactor (no length, perimeter or width of a human body is longer)",
                });
            }
        }
        Ok(YeadonMeasurements {
            file: file_label.to_owned(),
            conversion_factor,
            total_mass_kg: total_mass.filter(|m| *m > 0.0),
            total_mass_written_kg: total_mass,
            values_m,
        })
    }

    /// Reads and parses a measurement file (the path as the caller resolved
    /// it; errors name it as displayed).
    pub fn from_file(path: &Path) -> Result<Self, BodyError> {
        let label = path.display().to_string();
        let text = std::fs::read_to_string(path).map_err(|e| BodyError::Read {
            file: label.clone(),
            reason: e.to_string(),
        })?;
        Self::from_text(&text, &label)
    }

    /// The file label.
    pub fn file(&self) -> &str {
        &self.file
    }

    /// Metres per unit of the file.
    pub fn conversion_factor(&self) -> f64 {
        self.conversion_factor
    }

    /// The weighed mass the densities are scaled to, if given and positive (kg).
    pub fn total_mass_kg(&self) -> Option<f64> {
        self.total_mass_kg
    }

    /// `totalmass` as the file writes it, whatever its sign (`None` if
    /// absent): a value not positive is the package's "not weighed" (its
    /// template writes `-1`), so the densities are used as they are, and
    /// the body's summary says so.
    pub fn total_mass_written_kg(&self) -> Option<f64> {
        self.total_mass_written_kg
    }

    /// Measurement `name` in metres, as in the file (not averaged), or
    /// `None` for an unknown name.
    pub fn get_m(&self, name: &str) -> Option<f64> {
        index_of(name).map(|k| self.values_m[k])
    }

    /// Measurement `name` (a left-limb or torso name) averaged with its
    /// right-limb partner (`La…`↔`Lb…`, `Lj…`↔`Lk…`), as the package does.
    pub(super) fn sym(&self, name: &str) -> f64 {
        let own = self.get_m(name).unwrap_or(f64::NAN);
        let partner = match name.get(..2) {
            Some("La") => format!("Lb{}", &name[2..]),
            Some("Lj") => format!("Lk{}", &name[2..]),
            _ => return own,
        };
        0.5 * (own + self.get_m(&partner).unwrap_or(f64::NAN))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn limbs_are_averaged_with_their_partner() {
        // Units of 1/32 m (exact in binary, so the averages are exact), the
        // largest value 95/32 m inside the 3 m bound.
        let mut text = String::from("measurementconversionfactor: 0.03125\n");
        for (k, name) in MEASUREMENT_NAMES.iter().enumerate() {
            text.push_str(&format!("{name}: {}\n", 1.0 + k as f64));
        }
        let m = YeadonMeasurements::from_text(&text, "t").expect("valid");
        // La2L is index 21, Lb2L index 39; Lj1L 57, Lk1L 76; Ls1L 0.
        assert_eq!(m.sym("La2L"), 0.5 * (22.0 + 40.0) / 32.0);
        assert_eq!(m.sym("Lj1L"), 0.5 * (58.0 + 77.0) / 32.0);
        assert_eq!(m.sym("Ls1L"), 1.0 / 32.0);
    }

    #[test]
    fn conversion_factor_applies_to_lengths_not_to_totalmass() {
        let mut text = String::from("measurementconversionfactor = 0.01\ntotalmass = 50 # kg\n");
        for name in MEASUREMENT_NAMES {
            text.push_str(&format!("{name} = 10\n"));
        }
        let m = YeadonMeasurements::from_text(&text, "t").expect("valid");
        assert_eq!(m.total_mass_kg(), Some(50.0));
        assert!((m.get_m("Lj5p").unwrap_or(0.0) - 0.1).abs() < 1e-15);
    }
}
