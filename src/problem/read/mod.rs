//! Reading a problem file: TOML text → a validated [`Problem`], or a
//! [`ProblemError`] naming the file, the dotted key, the value (short form,
//! control characters escaped, long echoes cut) and what is allowed.
//!
//! Order: parse; reject a control character in any key or string anywhere
//! (so no later message can echo one raw); then each section, `[model]`
//! before `[dismount]` (a release velocity needs `g`) and `[gymnast]` before
//! the keys bounded by the body (`H / inertia_min`, the `Icm` spread, the
//! strategy range); last the checks that join sections (the turn during
//! impact).

mod body;
mod dismount;
mod flight;
mod gymnast;
mod settings;

use toml::{Table, Value};

use super::limits;
use super::Limit;
use super::{ModelSettings, Problem, ProblemError, Strategy, Uncertainty};
use crate::fmt::{cut, num, ECHO_MAX_CHARS};

/// Parse and validate `text`; `file` names it in every error.
pub(super) fn problem(text: &str, file: &str) -> Result<Problem, ProblemError> {
    let table: Table = text
        .parse()
        .map_err(|e: toml::de::Error| ProblemError::Syntax {
            file: file.to_string(),
            reason: cut(e.message().trim(), PARSER_MAX_CHARS) + &span_hint(text, e.span()),
        })?;
    let r = Reader { file };
    r.no_control_characters(&table, "")?;
    r.problem(&table)
}

/// Longest parser message kept (characters): the parser's own sentences
/// are short, but some quote the input.
const PARSER_MAX_CHARS: usize = 200;

/// `s` as a message echoes it ([`crate::fmt::echo`]: escaped, cut to
/// [`ECHO_MAX_CHARS`] characters).
pub(super) fn show_str(s: &str) -> String {
    crate::fmt::echo(s)
}

/// A TOML value as shown in a message: numbers in short form
/// ([`crate::fmt::num`]), strings quoted and escaped, the whole cut to
/// [`ECHO_MAX_CHARS`] characters.
fn show(v: &Value) -> String {
    fn render(v: &Value, out: &mut String) {
        if out.chars().count() > ECHO_MAX_CHARS {
            return;
        }
        match v {
            Value::String(s) => {
                out.push('"');
                out.push_str(&show_str(s));
                out.push('"');
            }
            Value::Integer(i) => out.push_str(&i.to_string()),
            Value::Float(x) => out.push_str(&num(*x)),
            Value::Boolean(b) => out.push_str(&b.to_string()),
            Value::Datetime(d) => out.push_str(&d.to_string()),
            Value::Array(a) => {
                out.push('[');
                for (k, item) in a.iter().enumerate() {
                    if k > 0 {
                        out.push_str(", ");
                    }
                    render(item, out);
                    if out.chars().count() > ECHO_MAX_CHARS {
                        return;
                    }
                }
                out.push(']');
            }
            Value::Table(_) => out.push_str("a table"),
        }
    }
    let mut out = String::new();
    render(v, &mut out);
    if out.chars().count() > ECHO_MAX_CHARS {
        out = out.chars().take(ECHO_MAX_CHARS).collect();
        out.push('…');
    }
    out
}

/// `` (line L, column C: `TEXT`)`` of the error's start, counted in characters,
/// with the text of that line (escaped, cut).
fn span_hint(text: &str, span: Option<std::ops::Range<usize>>) -> String {
    let Some(s) = span else {
        return String::new();
    };
    let mut start = s.start.min(text.len());
    while !text.is_char_boundary(start) {
        start -= 1;
    }
    let before = &text[..start];
    let line = before.matches('\n').count() + 1;
    let column = before.rsplit('\n').next().map_or(0, |l| l.chars().count()) + 1;
    // The line itself, which names the key the parser's message may not
    // (a duplicate table, an integer too large for TOML).
    let from = before.rfind('\n').map_or(0, |k| k + 1);
    let to = text[start..].find('\n').map_or(text.len(), |k| start + k);
    let whole: Vec<char> = text[from..to].trim_end().chars().collect();
    // A long line is quoted around the column, so that what the parser
    // points at is in the quote.
    let shown = if whole.len() <= LINE_MAX_CHARS {
        cut(text[from..to].trim(), LINE_MAX_CHARS)
    } else {
        let half = LINE_MAX_CHARS / 2;
        let first = (column - 1)
            .saturating_sub(half)
            .min(whole.len() - LINE_MAX_CHARS);
        let window: String = whole[first..first + LINE_MAX_CHARS].iter().collect();
        let lead = if first > 0 { "…" } else { "" };
        let tail = if first + LINE_MAX_CHARS < whole.len() {
            "…"
        } else {
            ""
        };
        format!("{lead}{}{tail}", cut(&window, LINE_MAX_CHARS))
    };
    if shown.is_empty() {
        format!(" (line {line}, column {column})")
    } else {
        format!(" (line {line}, column {column}: `{shown}`)")
    }
}

/// Longest line quoted in a TOML syntax error (characters).
const LINE_MAX_CHARS: usize = 80;

/// Reads keys out of a parsed table, turning every defect into a
/// [`ProblemError`] that names `file` and the dotted key.
struct Reader<'a> {
    file: &'a str,
}

const TOP_KEYS: &[&str] = &[
    "name",
    "gymnast",
    "dismount",
    "model",
    "uncertainty",
    "strategy",
    "body",
    "takeoff",
    "technique",
];
const TAKEOFF_KEYS: &[&str] = &[
    "cm_height_m",
    "vx_m_s",
    "vy_m_s",
    "angular_momentum_kg_m2_s",
    "trunk_angle_rad",
    "somersaults",
    "shape",
];
const TECHNIQUE_KEYS: &[&str] = &[
    "flight_shape",
    "tuck_duration_s",
    "landing_shape",
    "landing_s",
    "open_s",
    "opening_duration_s",
];
/// `[uncertainty]` keys of a flight problem (`angular_momentum_rel` is
/// shared with the touchdown keys).
const FLIGHT_UNCERTAINTY_KEYS: &[&str] = &[
    "takeoff_vx_m_s",
    "takeoff_vy_m_s",
    "takeoff_trunk_angle_rad",
    "open_timing_s",
    "angular_momentum_rel",
];
/// `[uncertainty]` keys the flight determines on a flight problem.
const TOUCHDOWN_ONLY_UNCERTAINTY_KEYS: &[&str] =
    &["touchdown_timing_s", "icm_kg_m2", "vx0_m_s", "vy0_m_s"];
const GYMNAST_KEYS: &[&str] = &[
    "height_m",
    "mass_kg",
    "toe_m",
    "heel_m",
    "inertia_min_kg_m2",
    "inertia_max_kg_m2",
    "radius_curve",
];
const DISMOUNT_KEYS: &[&str] = &[
    "angular_momentum_kg_m2_s",
    "angular_momentum_range_kg_m2_s",
    "vx0_m_s",
    "vy0_m_s",
    "release_vy_m_s",
    "flight_time_s",
];
const MODEL_KEYS: &[&str] = &["impact_duration_s", "gravity_m_s2", "balance_rule"];
const UNCERTAINTY_KEYS: &[&str] = &[
    "touchdown_timing_s",
    "icm_kg_m2",
    "angular_momentum_rel",
    "vx0_m_s",
    "vy0_m_s",
];
const STRATEGY_KEYS: &[&str] = &["touchdown_icm_range_kg_m2", "touchdown_shapes"];

/// `what in RANGE`, the usual `allowed` text.
fn within(what: &str, limit: &Limit) -> String {
    format!("{what} in {}", limit.describe())
}

/// `(nominal, range)`: a number (no range) or `[lo, hi]` (nominal the
/// midpoint).
type NumberOrRange = (f64, Option<[f64; 2]>);

/// `[lo, hi]` of one sign, neither 0, `lo <= hi`, both in `[h_min, h_max]`
/// in magnitude.
fn same_sign_range(lo: f64, hi: f64, h_min: f64, h_max: f64) -> bool {
    lo <= hi
        && lo != 0.0
        && hi != 0.0
        && lo.signum() == hi.signum()
        && lo.abs().min(hi.abs()) >= h_min
        && lo.abs().max(hi.abs()) <= h_max
}

/// A TOML number (integer or float) as `f64`.
fn as_f64(v: &Value) -> Option<f64> {
    match v {
        Value::Float(x) => Some(*x),
        Value::Integer(i) => Some(*i as f64),
        _ => None,
    }
}

impl Reader<'_> {
    fn invalid(&self, key: &str, value: impl Into<String>, allowed: &str) -> ProblemError {
        ProblemError::Invalid {
            file: self.file.to_string(),
            key: show_str(key),
            value: value.into(),
            allowed: allowed.to_string(),
        }
    }

    fn missing(&self, key: &str, allowed: &str) -> ProblemError {
        ProblemError::Missing {
            file: self.file.to_string(),
            key: key.to_string(),
            allowed: allowed.to_string(),
        }
    }

    /// Every key and every string value, at any depth, free of control
    /// characters (names are one line; NUL and escapes must not reach a
    /// page, a CSV cell or a terminal).
    fn no_control_characters(&self, table: &Table, prefix: &str) -> Result<(), ProblemError> {
        let found = |s: &str| {
            s.chars()
                .enumerate()
                .find(|(_, c)| c.is_control())
                .map(|(k, c)| {
                    format!(
                        "text without control characters (found \\u{{{:x}}} at character {})",
                        c as u32,
                        k + 1
                    )
                })
        };
        fn walk_value<'v>(v: &'v Value, dotted: String, out: &mut Vec<(String, &'v Value)>) {
            match v {
                Value::Array(a) => {
                    for (k, item) in a.iter().enumerate() {
                        walk_value(item, format!("{dotted}[{k}]"), out);
                    }
                }
                _ => out.push((dotted, v)),
            }
        }
        for (key, v) in table {
            let dotted = format!("{prefix}{key}");
            if let Some(why) = found(key) {
                return Err(self.invalid(&dotted, "(a key)", &format!("a key of {why}")));
            }
            if let Value::Table(t) = v {
                self.no_control_characters(t, &format!("{dotted}."))?;
                continue;
            }
            let mut leaves = Vec::new();
            walk_value(v, dotted, &mut leaves);
            for (dotted, leaf) in leaves {
                match leaf {
                    Value::String(s) => {
                        if let Some(why) = found(s) {
                            return Err(self.invalid(&dotted, show(leaf), &why));
                        }
                    }
                    Value::Table(t) => self.no_control_characters(t, &format!("{dotted}."))?,
                    _ => {}
                }
            }
        }
        Ok(())
    }

    fn only(&self, table: &Table, prefix: &str, keys: &[&str]) -> Result<(), ProblemError> {
        match table.keys().find(|k| !keys.contains(&k.as_str())) {
            Some(k) => Err(ProblemError::Unknown {
                file: self.file.to_string(),
                key: show_str(&format!("{prefix}{k}")),
                allowed: keys.join(", "),
            }),
            None => Ok(()),
        }
    }

    fn section<'t>(&self, table: &'t Table, key: &str) -> Result<Option<&'t Table>, ProblemError> {
        match table.get(key) {
            None => Ok(None),
            Some(Value::Table(t)) => Ok(Some(t)),
            Some(v) => Err(self.invalid(key, show(v), "a table [..] section")),
        }
    }

    fn required_section<'t>(&self, table: &'t Table, key: &str) -> Result<&'t Table, ProblemError> {
        self.section(table, key)?
            .ok_or_else(|| self.missing(key, "a table [..] section"))
    }

    /// A finite number (TOML integer or float) inside `limit`; `what` says
    /// what it is ("a mass").
    fn number(
        &self,
        table: &Table,
        section: &str,
        key: &str,
        what: &str,
        limit: &Limit,
    ) -> Result<Option<f64>, ProblemError> {
        let dotted = format!("{section}.{key}");
        let allowed = within(what, limit);
        let Some(v) = table.get(key) else {
            return Ok(None);
        };
        let x = as_f64(v).ok_or_else(|| self.invalid(&dotted, show(v), &allowed))?;
        if !x.is_finite() || !limit.contains(x) {
            return Err(self.invalid(&dotted, num(x), &allowed));
        }
        Ok(Some(x))
    }

    fn required(
        &self,
        table: &Table,
        section: &str,
        key: &str,
        what: &str,
        limit: &Limit,
    ) -> Result<f64, ProblemError> {
        self.number(table, section, key, what, limit)?
            .ok_or_else(|| self.missing(&format!("{section}.{key}"), &within(what, limit)))
    }

    /// A `[lo, hi]` pair of finite numbers satisfying `ok`.
    fn pair(
        &self,
        t: &Table,
        dotted: &str,
        key: &str,
        ok: impl Fn(f64, f64) -> bool,
        allowed: &str,
    ) -> Result<Option<[f64; 2]>, ProblemError> {
        let Some(v) = t.get(key) else {
            return Ok(None);
        };
        let nums: Option<Vec<f64>> = match v {
            Value::Array(a) if a.len() == 2 => a.iter().map(as_f64).collect(),
            _ => None,
        };
        match nums {
            Some(p) if p.iter().all(|x| x.is_finite()) && ok(p[0], p[1]) => Ok(Some([p[0], p[1]])),
            _ => Err(self.invalid(dotted, show(v), allowed)),
        }
    }

    fn problem(&self, top: &Table) -> Result<Problem, ProblemError> {
        self.only(top, "", TOP_KEYS)?;
        let name_rule = format!(
            "a non-empty one-line string of at most {} characters",
            limits::NAME_MAX_CHARS
        );
        let name = match top.get("name") {
            Some(Value::String(s))
                if !s.trim().is_empty() && s.chars().count() <= limits::NAME_MAX_CHARS =>
            {
                s.clone()
            }
            Some(v) => return Err(self.invalid("name", show(v), &name_rule)),
            None => return Err(self.missing("name", &name_rule)),
        };
        let g = self.section(top, "gymnast")?;
        let b = self.section(top, "body")?;
        let flight_tables = self.flight_tables(top, g.is_some(), b.is_some())?;
        let d = match flight_tables {
            None => Some(self.required_section(top, "dismount")?),
            Some(_) => {
                if let Some(v) = top.get("dismount") {
                    return Err(self.invalid(
                        "dismount",
                        show(v),
                        "no [dismount] in a problem with [takeoff]: the flight determines the \
                         touchdown (H, vx0, vy0 come from [takeoff] and the nominal flight, \
                         docs/model.md §11)",
                    ));
                }
                None
            }
        };
        let model = match self.section(top, "model")? {
            Some(m) => self.model(m)?,
            None => ModelSettings::default(),
        };
        let strategy_table = self.section(top, "strategy")?;
        let default_line = match flight_tables {
            Some((_, technique)) => self.default_touchdown_line(technique, strategy_table)?,
            None => None,
        };
        let (gymnast, body) = match (g, b) {
            (Some(g), None) => {
                if let Some(t) = strategy_table {
                    if let Some(v) = t.get("touchdown_shapes") {
                        return Err(self.invalid(
                            "strategy.touchdown_shapes",
                            show(v),
                            "a [body] section to take the shapes from (a [gymnast] problem has none)",
                        ));
                    }
                }
                (self.gymnast(g)?, None)
            }
            (None, Some(b)) => {
                let (g, body) = self.body(b, strategy_table, default_line.as_ref())?;
                (g, Some(body))
            }
            (Some(g), Some(_)) => {
                let key = g
                    .keys()
                    .next()
                    .map_or("gymnast".to_string(), |k| format!("gymnast.{k}"));
                return Err(self.invalid(
                    &key,
                    "(given with [body])",
                    "either [gymnast] (mass_kg, toe_m, heel_m, inertia_min_kg_m2, inertia_max_kg_m2, \
                     radius_curve) or [body] (which gives the mass, the inertia range and r), not both",
                ));
            }
            (None, None) => {
                return Err(self.missing(
                    "gymnast",
                    "a table [..] section (or a [body] section instead)",
                ))
            }
        };
        let uncertainty_table = self.section(top, "uncertainty")?;
        let (dismount, flight, uncertainty) = match (d, flight_tables, &body) {
            (Some(d), _, _) => {
                let dismount = self.dismount(d, &gymnast, model.gravity_m_s2)?;
                let uncertainty = match uncertainty_table {
                    Some(u) => self.uncertainty(u, &gymnast)?,
                    None => Uncertainty::default(),
                };
                (dismount, None, uncertainty)
            }
            (None, Some((takeoff, technique)), Some(body)) => {
                let (fu, uncertainty) = self.flight_uncertainty(uncertainty_table)?;
                let (flight, dismount) =
                    self.flight(takeoff, technique, body, &gymnast, &model, fu)?;
                (dismount, Some(flight), uncertainty)
            }
            // flight_tables() requires [body] with [takeoff], and a problem
            // without [takeoff] has d.
            _ => return Err(self.missing("dismount", "a table [..] section")),
        };
        self.impact_turn(&model, &gymnast, &dismount)?;
        let strategy = match strategy_table {
            Some(t) => self.strategy(t, &gymnast)?,
            None => Strategy {
                touchdown_icm_range_kg_m2: None,
            },
        };
        Ok(Problem {
            name,
            source: self.file.to_string(),
            gymnast,
            dismount,
            model,
            uncertainty,
            strategy,
            body,
            flight,
        })
    }
}
