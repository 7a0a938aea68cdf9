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

use toml::{Table, Value};

use super::bounds::{round6_down, round6_up};
use super::limits;
use super::Limit;
use super::{
    Dismount, Gymnast, ModelSettings, Problem, ProblemBody, ProblemError, Strategy, Uncertainty,
};
use crate::balance::BalanceRule;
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

    fn gymnast(&self, t: &Table) -> Result<Gymnast, ProblemError> {
        self.only(t, "gymnast.", GYMNAST_KEYS)?;
        let s = "gymnast";
        let height_m = self.number(t, s, "height_m", "a height", &limits::HEIGHT_M)?;
        let mass_kg = self.required(t, s, "mass_kg", "a mass", &limits::MASS_KG)?;
        let toe_m = self.required(t, s, "toe_m", "a length", &limits::FOOT_M)?;
        let heel_m = self.required(t, s, "heel_m", "a length", &limits::FOOT_M)?;
        // Icm = m k² with the radius of gyration k in its range.
        let k = limits::GYRATION_M;
        let icm = Limit {
            lo: mass_kg * k.lo * k.lo,
            hi: mass_kg * k.hi * k.hi,
            unit: "kg m²",
            ..k
        };
        let what = format!(
            "a moment of inertia mass_kg × k² with radius of gyration k in {}, that is",
            k.describe()
        );
        let imin = self.required(t, s, "inertia_min_kg_m2", &what, &icm)?;
        let imax = self.required(t, s, "inertia_max_kg_m2", &what, &icm)?;
        if imin >= imax {
            return Err(self.invalid(
                "gymnast.inertia_min_kg_m2",
                num(imin),
                &format!("less than gymnast.inertia_max_kg_m2 = {}", num(imax)),
            ));
        }
        // Some |H| must turn at least OMEGA0_MIN at Imax and at most
        // OMEGA0_MAX at Imin (the dismount's bounds).
        let spread = limits::OMEGA0_MAX_RAD_S / limits::OMEGA0_MIN_RAD_S;
        if imax > spread * imin {
            return Err(self.invalid(
                "gymnast.inertia_max_kg_m2",
                num(imax),
                &format!(
                    "at most {} × gymnast.inertia_min_kg_m2 = {} kg m², so that some angular momentum turns \
                     the body at {} to {} rad/s over the inertia range",
                    num(spread),
                    num(round6_down(spread * imin)),
                    num(limits::OMEGA0_MIN_RAD_S),
                    num(limits::OMEGA0_MAX_RAD_S)
                ),
            ));
        }
        let curve = self.radius_curve(t, imin, imax, toe_m, heel_m)?;
        Ok(Gymnast {
            height_m,
            mass_kg,
            toe_m,
            heel_m,
            inertia_min_kg_m2: imin,
            inertia_max_kg_m2: imax,
            radius_curve: curve,
            line: None,
        })
    }

    fn radius_curve(
        &self,
        t: &Table,
        imin: f64,
        imax: f64,
        toe: f64,
        heel: f64,
    ) -> Result<Vec<[f64; 2]>, ProblemError> {
        let key = "gymnast.radius_curve";
        let shape = format!(
            "an array of [Icm kg m², r m] pairs, Icm positive and strictly increasing, r in {}",
            limits::RADIUS_M.describe()
        );
        let arr = match t.get("radius_curve") {
            None => return Err(self.missing(key, &shape)),
            Some(Value::Array(a)) if !a.is_empty() => a,
            Some(v) => return Err(self.invalid(key, show(v), &shape)),
        };
        let mut points: Vec<[f64; 2]> = Vec::with_capacity(arr.len());
        for (k, item) in arr.iter().enumerate() {
            let bad = || self.invalid(&format!("{key}[{k}]"), show(item), &shape);
            let pair = match item {
                Value::Array(p) if p.len() == 2 => p,
                _ => return Err(bad()),
            };
            let (Some(x), Some(r)) = (as_f64(&pair[0]), as_f64(&pair[1])) else {
                return Err(bad());
            };
            if !(x.is_finite() && x > 0.0 && limits::RADIUS_M.contains(r)) {
                return Err(bad());
            }
            if points.last().is_some_and(|p| x <= p[0]) {
                return Err(bad());
            }
            points.push([x, r]);
        }
        let first = points[0][0];
        let last = points[points.len() - 1][0];
        if first > imin || last < imax {
            return Err(self.invalid(
                key,
                show(&t["radius_curve"]),
                &format!(
                    "Icm points covering [inertia_min_kg_m2, inertia_max_kg_m2] = [{}, {}]",
                    num(imin),
                    num(imax)
                ),
            ));
        }
        // r must exceed both foot lengths over the whole range (otherwise the
        // static window asin(dt/r), asin(dh/r) does not exist). A piecewise
        // linear curve attains its minimum at a node or at an end.
        let probe = Gymnast {
            height_m: None,
            mass_kg: 1.0,
            toe_m: toe,
            heel_m: heel,
            inertia_min_kg_m2: imin,
            inertia_max_kg_m2: imax,
            radius_curve: points.clone(),
            line: None,
        };
        let foot = toe.max(heel);
        let candidates = points
            .iter()
            .map(|p| p[0])
            .filter(|x| *x > imin && *x < imax)
            .chain([imin, imax]);
        for icm in candidates {
            let r = probe.radius_m(icm);
            if r <= foot {
                return Err(self.invalid(
                    key,
                    show(&t["radius_curve"]),
                    &format!(
                        "r greater than gymnast.toe_m and gymnast.heel_m (max {}) over the inertia range; r({}) = {}",
                        num(foot),
                        num(icm),
                        num(r)
                    ),
                ));
            }
        }
        Ok(points)
    }

    fn dismount(&self, t: &Table, g: &Gymnast, gravity: f64) -> Result<Dismount, ProblemError> {
        self.only(t, "dismount.", DISMOUNT_KEYS)?;
        let s = "dismount";
        // ω0 = H / Icm is largest at inertia_min, smallest at inertia_max.
        let imin = g.inertia_min_kg_m2;
        let h_max = limits::OMEGA0_MAX_RAD_S * imin;
        let h_min = limits::OMEGA0_MIN_RAD_S * g.inertia_max_kg_m2;
        let h = self.angular_momentum(
            t,
            "dismount",
            "angular_momentum_kg_m2_s",
            [h_min, h_max],
            ["inertia_max_kg_m2", "inertia_min_kg_m2"],
        )?;
        let range_key = "dismount.angular_momentum_range_kg_m2_s";
        let range = self.pair(
            t,
            range_key,
            "angular_momentum_range_kg_m2_s",
            |lo, hi| same_sign_range(lo, hi, h_min, h_max),
            &format!(
                "[lo, hi] of one sign, lo <= hi, |lo|, |hi| in [{}, {}] kg m²/s, positive backward (|H| / \
                 inertia_max_kg_m2 at least {} rad/s, |H| / inertia_min_kg_m2 at most {} rad/s)",
                num(round6_up(h_min)),
                num(round6_down(h_max)),
                num(limits::OMEGA0_MIN_RAD_S),
                num(limits::OMEGA0_MAX_RAD_S)
            ),
        )?;
        let one_of =
            "either dismount.angular_momentum_kg_m2_s or dismount.angular_momentum_range_kg_m2_s";
        let (h, range) = match (h, range) {
            (Some(h), None) => (h, None),
            (None, Some([lo, hi])) => (0.5 * (lo + hi), Some([lo, hi])),
            (Some(_), Some(_)) => {
                return Err(self.invalid(
                    range_key,
                    show(&t["angular_momentum_range_kg_m2_s"]),
                    &format!("{one_of}, not both"),
                ))
            }
            (None, None) => return Err(self.missing("dismount.angular_momentum_kg_m2_s", one_of)),
        };
        let vx0 = self.required(t, s, "vx0_m_s", "a velocity", &limits::VX0_M_S)?;
        let vy0 = self.number(
            t,
            s,
            "vy0_m_s",
            "a negative (falling) velocity",
            &limits::VY0_M_S,
        )?;
        let vyr = self.number(
            t,
            s,
            "release_vy_m_s",
            "a velocity",
            &limits::RELEASE_VY_M_S,
        )?;
        let tf = self.number(t, s, "flight_time_s", "a time", &limits::FLIGHT_TIME_S)?;
        let either =
            "either dismount.vy0_m_s, or dismount.release_vy_m_s with dismount.flight_time_s";
        let (vy0, release) = match (vy0, vyr, tf) {
            (Some(v), None, None) => (v, None),
            (None, Some(vyr), Some(tf)) => {
                let v = vyr - gravity * tf;
                if !limits::VY0_M_S.contains(v) {
                    return Err(self.invalid(
                        "dismount.flight_time_s",
                        num(tf),
                        &format!(
                            "a flight giving vy0 = release_vy_m_s - g t in {} (here {})",
                            limits::VY0_M_S.describe(),
                            num(v)
                        ),
                    ));
                }
                (v, Some([vyr, tf]))
            }
            (Some(_), _, _) => {
                let key = if vyr.is_some() {
                    "release_vy_m_s"
                } else {
                    "flight_time_s"
                };
                return Err(self.invalid(
                    &format!("dismount.{key}"),
                    "(given with vy0_m_s)",
                    either,
                ));
            }
            (None, Some(_), None) => return Err(self.missing("dismount.flight_time_s", either)),
            (None, None, Some(_)) => return Err(self.missing("dismount.release_vy_m_s", either)),
            (None, None, None) => return Err(self.missing("dismount.vy0_m_s", either)),
        };
        Ok(Dismount {
            angular_momentum_kg_m2_s: h,
            angular_momentum_range_kg_m2_s: range,
            vx0_m_s: vx0,
            vy0_m_s: vy0,
            release,
        })
    }

    /// An angular momentum (positive backward, negative forward) with
    /// `|H|` in `[h_min, h_max]`: [`limits::OMEGA0_MIN_RAD_S`] × the largest
    /// inertia and [`limits::OMEGA0_MAX_RAD_S`] × the smallest, named
    /// `names` (largest first).
    fn angular_momentum(
        &self,
        t: &Table,
        section: &str,
        key: &str,
        [h_min, h_max]: [f64; 2],
        [imax_name, imin_name]: [&str; 2],
    ) -> Result<Option<f64>, ProblemError> {
        let dotted = format!("{section}.{key}");
        let allowed = format!(
            "a non-zero H, |H| in [{}, {}] kg m²/s, positive backward (|H| / {imax_name} at least {} rad/s, \
             |H| / {imin_name} at most {} rad/s)",
            num(round6_up(h_min)),
            num(round6_down(h_max)),
            num(limits::OMEGA0_MIN_RAD_S),
            num(limits::OMEGA0_MAX_RAD_S)
        );
        let Some(v) = t.get(key) else {
            return Ok(None);
        };
        let x = as_f64(v).ok_or_else(|| self.invalid(&dotted, show(v), &allowed))?;
        // h_min > 0 (an inertia times a rate), so this also refuses 0 and NaN.
        if !(h_min..=h_max).contains(&x.abs()) {
            return Err(self.invalid(&dotted, num(x), &allowed));
        }
        Ok(Some(x))
    }

    /// The body's turn during impact at the fastest touchdown rotation,
    /// `(H_max / inertia_min) · impact_duration_s / 2`, at most
    /// [`limits::IMPACT_TURN_MAX_RAD`].
    fn impact_turn(
        &self,
        model: &ModelSettings,
        g: &Gymnast,
        d: &Dismount,
    ) -> Result<(), ProblemError> {
        // The largest |H| (a forward somersault's range is negative).
        let h_max = d
            .angular_momentum_range_kg_m2_s
            .map_or(d.angular_momentum_kg_m2_s.abs(), |[lo, hi]| {
                lo.abs().max(hi.abs())
            });
        let omega_max = h_max / g.inertia_min_kg_m2;
        let turn = omega_max * model.impact_duration_s / 2.0;
        if turn <= limits::IMPACT_TURN_MAX_RAD {
            return Ok(());
        }
        let short = |x: f64| num(super::round6(x));
        Err(self.invalid(
            "model.impact_duration_s",
            num(model.impact_duration_s),
            &format!(
                "at most {} s for this dismount: the body may turn at most {} rad during impact, \
                 and at its fastest touchdown rotation, H / inertia_min_kg_m2 = {} rad/s, it turns {} rad",
                num(round6_down(2.0 * limits::IMPACT_TURN_MAX_RAD / omega_max)),
                num(limits::IMPACT_TURN_MAX_RAD),
                short(omega_max),
                short(turn)
            ),
        ))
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

    fn uncertainty(&self, t: &Table, g: &Gymnast) -> Result<Uncertainty, ProblemError> {
        if let Some((k, v)) = t.iter().find(|(k, _)| {
            FLIGHT_UNCERTAINTY_KEYS.contains(&k.as_str()) && !UNCERTAINTY_KEYS.contains(&k.as_str())
        }) {
            return Err(self.invalid(
                &format!("uncertainty.{k}"),
                show(v),
                &format!(
                    "a [takeoff] section: this key is the spread of a flight's input, and the problem has no flight \
                     (without [takeoff] the keys are {})",
                    UNCERTAINTY_KEYS.join(", ")
                ),
            ));
        }
        self.only(t, "uncertainty.", UNCERTAINTY_KEYS)?;
        let d = Uncertainty::default();
        let s = "uncertainty";
        let sd = |key: &str, limit: &Limit, default: f64| -> Result<f64, ProblemError> {
            Ok(self
                .number(t, s, key, "a standard deviation", limit)?
                .unwrap_or(default))
        };
        // The Icm spread may not exceed the body's own range either.
        let body = g.inertia_max_kg_m2 - g.inertia_min_kg_m2;
        let icm = Limit {
            hi: limits::ICM_SD_KG_M2.hi.min(body),
            ..limits::ICM_SD_KG_M2
        };
        Ok(Uncertainty {
            touchdown_timing_s: sd(
                "touchdown_timing_s",
                &limits::TIMING_SD_S,
                d.touchdown_timing_s,
            )?,
            icm_kg_m2: sd("icm_kg_m2", &icm, d.icm_kg_m2)?,
            angular_momentum_rel: sd(
                "angular_momentum_rel",
                &limits::H_SD_REL,
                d.angular_momentum_rel,
            )?,
            vx0_m_s: sd("vx0_m_s", &limits::VELOCITY_SD_M_S, d.vx0_m_s)?,
            vy0_m_s: sd("vy0_m_s", &limits::VELOCITY_SD_M_S, d.vy0_m_s)?,
        })
    }

    fn strategy(&self, t: &Table, g: &Gymnast) -> Result<Strategy, ProblemError> {
        self.only(t, "strategy.", STRATEGY_KEYS)?;
        let (imin, imax) = (g.inertia_min_kg_m2, g.inertia_max_kg_m2);
        let range = self.pair(
            t,
            "strategy.touchdown_icm_range_kg_m2",
            "touchdown_icm_range_kg_m2",
            |lo, hi| lo >= imin && hi <= imax && lo <= hi,
            &format!(
                "[lo, hi] in kg m² with inertia_min_kg_m2 = {} <= lo <= hi <= inertia_max_kg_m2 = {}",
                num(imin),
                num(imax)
            ),
        )?;
        Ok(Strategy {
            touchdown_icm_range_kg_m2: range,
        })
    }

    fn model(&self, t: &Table) -> Result<ModelSettings, ProblemError> {
        self.only(t, "model.", MODEL_KEYS)?;
        let d = ModelSettings::default();
        let s = "model";
        let impact_duration_s = self
            .number(
                t,
                s,
                "impact_duration_s",
                "an impact duration",
                &limits::IMPACT_DURATION_S,
            )?
            .unwrap_or(d.impact_duration_s);
        let gravity_m_s2 = self
            .number(
                t,
                s,
                "gravity_m_s2",
                "an acceleration",
                &limits::GRAVITY_M_S2,
            )?
            .unwrap_or(d.gravity_m_s2);
        let rules = "\"capture\" or \"paper\"";
        let balance_rule = match t.get("balance_rule") {
            None => d.balance_rule,
            Some(v @ Value::String(name)) => BalanceRule::parse(name)
                .ok_or_else(|| self.invalid("model.balance_rule", show(v), rules))?,
            Some(v) => return Err(self.invalid("model.balance_rule", show(v), rules)),
        };
        Ok(ModelSettings {
            impact_duration_s,
            gravity_m_s2,
            balance_rule,
        })
    }
}

const BODY_KEYS: &[&str] = &[
    "model",
    "sex",
    "mass_kg",
    "height_m",
    "measurements",
    "formulas",
    "toe_m",
    "heel_m",
    "shapes",
];
const SHAPE_KEYS: &[&str] = &[
    "hip_flexion_rad",
    "knee_flexion_rad",
    "shoulder_flexion_rad",
];

/// Largest relative difference between `body.mass_kg` and a Yeadon model's
/// own mass (the file's `totalmass`, or Dempster's densities without one).
const YEADON_MASS_REL: f64 = 0.01;

impl Reader<'_> {
    /// A string key of `[body]`.
    fn body_string<'t>(
        &self,
        t: &'t Table,
        key: &str,
        allowed: &str,
    ) -> Result<Option<&'t str>, ProblemError> {
        match t.get(key) {
            None => Ok(None),
            Some(Value::String(s)) if !s.is_empty() => Ok(Some(s.as_str())),
            Some(v) => Err(self.invalid(&format!("body.{key}"), show(v), allowed)),
        }
    }

    /// A key `[body]` does not take with this model.
    fn not_with(&self, t: &Table, key: &str, model: &str) -> Result<(), ProblemError> {
        match t.get(key) {
            Some(v) => Err(self.invalid(
                &format!("body.{key}"),
                show(v),
                &format!("no body.{key} with model = \"{model}\""),
            )),
            None => Ok(()),
        }
    }

    /// `[body]` (with `[body.shapes]`) and `strategy.touchdown_shapes`: the
    /// gymnast the window and planner see, and the body.
    fn body(
        &self,
        t: &Table,
        strategy: Option<&Table>,
        default_line: Option<&[String; 2]>,
    ) -> Result<(Gymnast, ProblemBody), ProblemError> {
        use super::body::{BodyModel, NamedShape};
        use super::line::LineDefect;
        use crate::body::{Body, Sex, StadiumSolidFormulas, YeadonMeasurements};
        self.only(t, "body.", BODY_KEYS)?;
        let s = "body";
        let models = "\"de-leva\" or \"yeadon\"";
        let model = self
            .body_string(t, "model", models)?
            .ok_or_else(|| self.missing("body.model", models))?;
        let body_err = |key: &str, value: String, e: crate::body::BodyError| {
            self.invalid(key, value, &format!("a valid body: {e}"))
        };
        let (body, model, height_m) = match model {
            "de-leva" => {
                self.not_with(t, "measurements", model)?;
                self.not_with(t, "formulas", model)?;
                let sexes = "\"female\" or \"male\"";
                let sex = match self.body_string(t, "sex", sexes)? {
                    Some("female") => Sex::Female,
                    Some("male") => Sex::Male,
                    Some(_) => return Err(self.invalid("body.sex", show(&t["sex"]), sexes)),
                    None => return Err(self.missing("body.sex", sexes)),
                };
                let mass = self.required(t, s, "mass_kg", "a mass", &limits::MASS_KG)?;
                let height = self.required(t, s, "height_m", "a height", &limits::HEIGHT_M)?;
                // The builder's own bounds are wider than the limits just
                // checked, so it refuses nothing a problem file can give.
                let body = Body::de_leva(sex, mass, height)
                    .map_err(|e| body_err("body.mass_kg", num(mass), e))?;
                (body, BodyModel::DeLeva, Some(height))
            }
            "yeadon" => {
                self.not_with(t, "sex", model)?;
                let file_rule = "a Yeadon measurement file (yeadon package format), path relative to the problem file";
                let given = self
                    .body_string(t, "measurements", file_rule)?
                    .ok_or_else(|| self.missing("body.measurements", file_rule))?;
                let formulas_rule = "\"corrected\" (the default) or \"yeadon-package\"";
                let (formulas, formulas_name) =
                    match self.body_string(t, "formulas", formulas_rule)? {
                        None | Some("corrected") => {
                            (StadiumSolidFormulas::CrossSection, "corrected")
                        }
                        Some("yeadon-package") => {
                            (StadiumSolidFormulas::YeadonPackage, "yeadon-package")
                        }
                        Some(_) => {
                            return Err(self.invalid(
                                "body.formulas",
                                show(&t["formulas"]),
                                formulas_rule,
                            ))
                        }
                    };
                let path = super::measurements_path(std::path::Path::new(self.file), given);
                let shown = show(&t["measurements"]);
                let text = super::read_text_of(
                    &path,
                    &show_str(&path.display().to_string()),
                    "a Yeadon measurement file",
                )
                .map_err(|e| {
                    self.invalid(
                        "body.measurements",
                        shown.clone(),
                        &format!("{file_rule}: {e}"),
                    )
                })?;
                let m = YeadonMeasurements::from_text(&text, &path.display().to_string())
                    .map_err(|e| body_err("body.measurements", shown.clone(), e))?;
                let body = Body::yeadon_with(&m, formulas)
                    .map_err(|e| body_err("body.measurements", shown.clone(), e))?;
                let own = body.mass_kg();
                if !limits::MASS_KG.contains(own) {
                    return Err(self.invalid(
                        "body.measurements",
                        shown,
                        &format!(
                            "a body whose mass lies in {} (this one: {} kg)",
                            limits::MASS_KG.describe(),
                            num(super::round6(own))
                        ),
                    ));
                }
                if let Some(mass) = self.number(t, s, "mass_kg", "a mass", &limits::MASS_KG)? {
                    if (mass - own).abs() > YEADON_MASS_REL * own {
                        return Err(self.invalid(
                            "body.mass_kg",
                            num(mass),
                            &format!(
                                "the Yeadon model's own mass {} kg within {} % (its totalmass, or Dempster's densities), or no body.mass_kg",
                                num(super::round6(own)),
                                num(100.0 * YEADON_MASS_REL)
                            ),
                        ));
                    }
                }
                let height = self.number(t, s, "height_m", "a height", &limits::HEIGHT_M)?;
                (
                    body,
                    BodyModel::Yeadon {
                        measurements: given.to_string(),
                        formulas: formulas_name.to_string(),
                        totalmass_kg: m.total_mass_written_kg(),
                    },
                    height,
                )
            }
            _ => return Err(self.invalid("body.model", show(&t["model"]), models)),
        };
        // The foot: de Leva's own by default; Yeadon's lies along the shank
        // and has no heel behind the ankle, so it needs both.
        let straight = body.pose(&crate::body::Shape::STRAIGHT);
        let (toe_default, heel_default) = match model {
            BodyModel::DeLeva => (
                Some(straight.toe_m[0] - straight.ankle_m[0]),
                Some(straight.ankle_m[0] - straight.heel_m[0]),
            ),
            BodyModel::Yeadon { .. } => (None, None),
        };
        let foot = |key: &str, default: Option<f64>| -> Result<f64, ProblemError> {
            match (
                self.number(t, s, key, "a length", &limits::FOOT_M)?,
                default,
            ) {
                (Some(x), _) => Ok(x),
                (None, Some(d)) => Ok(d),
                (None, None) => Err(self.missing(
                    &format!("body.{key}"),
                    &format!(
                        "{} (a Yeadon body's foot lies along the shank: give the flat foot)",
                        within("a length", &limits::FOOT_M)
                    ),
                )),
            }
        };
        let toe_m = foot("toe_m", toe_default)?;
        let heel_m = foot("heel_m", heel_default)?;
        let shapes = self.shapes(t)?;
        // strategy.touchdown_shapes: two different names of [body.shapes].
        let names: Vec<&str> = shapes.iter().map(|n| n.name.as_str()).collect();
        let rule = format!(
            "two different names of [body.shapes] ({}): the touchdown shape varies on the straight line between them",
            names.join(", ")
        );
        let explicit = strategy.and_then(|st| st.get("touchdown_shapes")).cloned();
        // A flight problem without the key: the line from the flight shape
        // to the landing shape (docs/model.md §11). A refusal of that line
        // names the missing key and says where the line came from.
        let key = "strategy.touchdown_shapes";
        let (v, derived) = match (explicit, default_line) {
            (Some(v), _) => (v, false),
            (None, Some([a, b])) => (
                Value::Array(vec![Value::String(a.clone()), Value::String(b.clone())]),
                true,
            ),
            (None, None) => return Err(self.missing(key, &rule)),
        };
        // `rule` and why this line breaks it (`detail`, after the names).
        let refuse = |rule: &str, [a, b]: [&str; 2], detail: &str| {
            let (a, b) = (show_str(a), show_str(b));
            if derived {
                self.missing(
                    key,
                    &format!(
                        "{rule}; the default `{a}` (technique.flight_shape) to `{b}` \
                         (technique.landing_shape) {detail}"
                    ),
                )
            } else {
                self.invalid(
                    key,
                    show(&v),
                    &format!("{rule}; from `{a}` to `{b}` it {detail}"),
                )
            }
        };
        let v = &v;
        let pick: Option<Vec<&NamedShape>> = match v {
            Value::Array(a) if a.len() == 2 => a
                .iter()
                .map(|x| match x {
                    Value::String(n) => shapes.iter().find(|s| &s.name == n),
                    _ => None,
                })
                .collect(),
            _ => None,
        };
        // A flight whose flight shape is its landing shape (a rigid flight)
        // has a one-shape line by default; a given line needs two shapes.
        let [a, b] = match pick.as_deref() {
            Some([a, b]) if a.name != b.name || derived => [(*a).clone(), (*b).clone()],
            _ if derived => {
                let names = default_line.map_or(["", ""], |[a, b]| [a.as_str(), b.as_str()]);
                return Err(refuse(&rule, names, "names a shape not in [body.shapes]"));
            }
            _ => return Err(self.invalid(key, show(v), &rule)),
        };
        let problem_body = ProblemBody {
            model,
            mass_kg: body.mass_kg(),
            height_m,
            shapes,
            touchdown_names: [a.name.clone(), b.name.clone()],
            touchdown: [a.shape, b.shape],
            body,
        };
        let max_foot = toe_m.max(heel_m);
        let (radius_curve, line) =
            super::line::tabulate(&problem_body, max_foot).map_err(|d| match d {
                LineDefect::NotMonotone([(s0, i0), (s1, i1)]) => refuse(
                    "two shapes with Icm strictly monotone between them",
                    [&a.name, &b.name],
                    &format!(
                        "is not (Icm {} to {} kg m² from s = {} to {})",
                        num(super::round6(i0)),
                        num(super::round6(i1)),
                        num(super::round6(s0)),
                        num(super::round6(s1)),
                    ),
                ),
                LineDefect::ShortRadius { s, icm_kg_m2, r_m } => refuse(
                    &format!(
                        "shapes whose ankle-to-CM distance r exceeds toe_m and heel_m (max {}) along the line",
                        num(max_foot)
                    ),
                    [&a.name, &b.name],
                    &format!(
                        "has r = {} m at s = {} (Icm {})",
                        num(super::round6(r_m)),
                        num(super::round6(s)),
                        num(super::round6(icm_kg_m2))
                    ),
                ),
                LineDefect::Series => refuse(
                    "two shapes between which the body's Icm and r can be tabulated",
                    [&a.name, &b.name],
                    "did not converge",
                ),
            })?;
        let n = radius_curve.len();
        let gymnast = Gymnast {
            height_m,
            mass_kg: problem_body.mass_kg,
            toe_m,
            heel_m,
            inertia_min_kg_m2: radius_curve[0][0],
            inertia_max_kg_m2: radius_curve[n - 1][0],
            radius_curve,
            line,
        };
        Ok((gymnast, problem_body))
    }

    /// `[body.shapes]`: at least two, at most [`limits::SHAPES_MAX`], each
    /// with the three angles inside [`crate::body::JointRanges::HUMAN`].
    fn shapes(&self, t: &Table) -> Result<Vec<super::NamedShape>, ProblemError> {
        use crate::body::{JointRanges, Shape};
        let key = "body.shapes";
        let rule = format!(
            "a table of 2 to {} named shapes, each {{ hip_flexion_rad, knee_flexion_rad, shoulder_flexion_rad }}",
            limits::SHAPES_MAX
        );
        let table = match t.get("shapes") {
            Some(Value::Table(s)) if s.len() >= 2 && s.len() <= limits::SHAPES_MAX => s,
            Some(v) => return Err(self.invalid(key, show(v), &rule)),
            None => return Err(self.missing(key, &rule)),
        };
        let h = JointRanges::HUMAN;
        let ranges = [
            ("hip_flexion_rad", h.hip),
            ("knee_flexion_rad", h.knee),
            ("shoulder_flexion_rad", h.shoulder),
        ];
        let mut out = Vec::new();
        for (name, v) in table {
            let dotted = format!("{key}.{name}");
            if name.trim().is_empty() || name.chars().count() > limits::SHAPE_NAME_MAX_CHARS {
                return Err(self.invalid(
                    &dotted,
                    "(a shape name)",
                    &format!(
                        "a shape name of 1 to {} characters",
                        limits::SHAPE_NAME_MAX_CHARS
                    ),
                ));
            }
            let Value::Table(st) = v else {
                return Err(self.invalid(&dotted, show(v), &rule));
            };
            self.only(st, &format!("{dotted}."), SHAPE_KEYS)?;
            let mut angles = [0.0; 3];
            for (k, (angle, range)) in ranges.iter().enumerate() {
                let limit = Limit::closed(range.min_rad, range.max_rad, "rad");
                let what = format!(
                    "shape `{name}`: a human {} angle",
                    &angle[..angle.len() - 4]
                );
                angles[k] = self.required(st, &dotted, angle, &what, &limit)?;
            }
            let shape = Shape::new(angles[0], angles[1], angles[2]);
            shape
                .validate(name)
                .map_err(|e| self.invalid(&dotted, show(v), &e.to_string()))?;
            out.push(super::NamedShape {
                name: name.clone(),
                shape,
            });
        }
        Ok(out)
    }
}

/// Reading `[takeoff]`, `[technique]` and a flight problem's
/// `[uncertainty]` (issue 9; docs/model.md §11).
impl Reader<'_> {
    /// `[takeoff]` and `[technique]`, both or neither; a flight needs
    /// `[body]` (the segments and the named shapes).
    fn flight_tables<'t>(
        &self,
        top: &'t Table,
        has_gymnast: bool,
        has_body: bool,
    ) -> Result<Option<(&'t Table, &'t Table)>, ProblemError> {
        let takeoff = self.section(top, "takeoff")?;
        let technique = self.section(top, "technique")?;
        let (takeoff, technique) = match (takeoff, technique) {
            (None, None) => return Ok(None),
            (Some(a), Some(b)) => (a, b),
            (Some(_), None) => {
                return Err(self.missing(
                    "technique",
                    "a table [..] section with the flight's shapes and timing (flight_shape, \
                     tuck_duration_s, open_s, opening_duration_s, and landing_shape or landing_s), \
                     since the problem has [takeoff]",
                ))
            }
            (None, Some(t)) => {
                let key = t
                    .keys()
                    .next()
                    .map_or("technique".to_string(), |k| format!("technique.{k}"));
                return Err(self.invalid(
                    &key,
                    "(given without [takeoff])",
                    "a [takeoff] section with it: [technique] describes the shapes of a flight, \
                     and [takeoff] its start (cm_height_m, vx_m_s, vy_m_s, angular_momentum_kg_m2_s, \
                     trunk_angle_rad, somersaults, shape)",
                ));
            }
        };
        if !has_body {
            let why = if has_gymnast {
                "a [body] section instead of [gymnast]: a flight needs the body's segments and named shapes, which [gymnast]'s inertia range and radius curve do not have"
            } else {
                "a [body] section: a flight needs the body's segments and named shapes"
            };
            return Err(self.invalid("takeoff", "(a flight)", why));
        }
        self.only(takeoff, "takeoff.", TAKEOFF_KEYS)?;
        self.only(technique, "technique.", TECHNIQUE_KEYS)?;
        Ok(Some((takeoff, technique)))
    }

    /// The touchdown line of a flight problem without
    /// `strategy.touchdown_shapes`: from `technique.flight_shape` to
    /// `technique.landing_shape`. Without either the landing shape must
    /// come from a given line (`technique.landing_s`), so the key is then
    /// required.
    fn default_touchdown_line(
        &self,
        technique: &Table,
        strategy: Option<&Table>,
    ) -> Result<Option<[String; 2]>, ProblemError> {
        if strategy.is_some_and(|s| s.contains_key("touchdown_shapes")) {
            return Ok(None);
        }
        let name = |key: &str| match technique.get(key) {
            Some(Value::String(s)) => Some(s.clone()),
            _ => None,
        };
        match (name("flight_shape"), name("landing_shape")) {
            (Some(a), Some(b)) => Ok(Some([a, b])),
            (_, None) if !technique.contains_key("landing_shape") => Err(self.missing(
                "technique.landing_shape",
                "the name of one of [body.shapes]; or strategy.touchdown_shapes, a touchdown line \
                 to take the landing shape from at technique.landing_s",
            )),
            // A missing or non-string name: the flight reader reports it.
            _ => Ok(None),
        }
    }

    /// A `[body.shapes]` name at `section.key`; an unknown name lists them.
    fn shape_name(
        &self,
        t: &Table,
        section: &str,
        key: &str,
        body: &ProblemBody,
    ) -> Result<Option<(String, crate::body::Shape)>, ProblemError> {
        let dotted = format!("{section}.{key}");
        let names: Vec<&str> = body.shapes.iter().map(|n| n.name.as_str()).collect();
        let rule = format!("the name of one of [body.shapes] ({})", names.join(", "));
        match t.get(key) {
            None => Ok(None),
            Some(Value::String(n)) => body
                .shapes
                .iter()
                .find(|s| &s.name == n)
                .map(|s| Some((s.name.clone(), s.shape)))
                .ok_or_else(|| self.invalid(&dotted, show(&t[key]), &rule)),
            Some(v) => Err(self.invalid(&dotted, show(v), &rule)),
        }
    }

    fn required_shape_name(
        &self,
        t: &Table,
        section: &str,
        key: &str,
        body: &ProblemBody,
    ) -> Result<(String, crate::body::Shape), ProblemError> {
        self.shape_name(t, section, key, body)?.ok_or_else(|| {
            let names: Vec<&str> = body.shapes.iter().map(|n| n.name.as_str()).collect();
            self.missing(
                &format!("{section}.{key}"),
                &format!("the name of one of [body.shapes] ({})", names.join(", ")),
            )
        })
    }

    /// A number, or `[lo, hi]` with `lo <= hi`, each inside `limit` and
    /// satisfying `ok`: `(nominal, range)`, the nominal a range's midpoint.
    #[allow(clippy::too_many_arguments)]
    fn number_or_range(
        &self,
        t: &Table,
        section: &str,
        key: &str,
        what: &str,
        limit: &Limit,
        ok: impl Fn(f64) -> bool,
        extra: &str,
    ) -> Result<Option<NumberOrRange>, ProblemError> {
        let dotted = format!("{section}.{key}");
        let allowed = format!(
            "{what}: a number, or [lo, hi] with lo <= hi for the planner to choose, each in {}{extra}",
            limit.describe()
        );
        let Some(v) = t.get(key) else {
            return Ok(None);
        };
        let good = |x: f64| x.is_finite() && limit.contains(x) && ok(x);
        match v {
            Value::Array(a) => {
                let p: Option<Vec<f64>> = if a.len() == 2 {
                    a.iter().map(as_f64).collect()
                } else {
                    None
                };
                match p {
                    Some(p) if good(p[0]) && good(p[1]) && p[0] <= p[1] => {
                        Ok(Some((0.5 * (p[0] + p[1]), Some([p[0], p[1]]))))
                    }
                    _ => Err(self.invalid(&dotted, show(v), &allowed)),
                }
            }
            _ => match as_f64(v) {
                Some(x) if good(x) => Ok(Some((x, None))),
                Some(x) => Err(self.invalid(&dotted, num(x), &allowed)),
                None => Err(self.invalid(&dotted, show(v), &allowed)),
            },
        }
    }

    /// A [`crate::flight::FlightError`] as a [`ProblemError`] naming the
    /// file and the key.
    fn flight_error(&self, e: crate::flight::FlightError) -> ProblemError {
        match e {
            crate::flight::FlightError::Invalid {
                key,
                value,
                allowed,
            } => self.invalid(key, num(value), &allowed),
            crate::flight::FlightError::Shape(e) => {
                self.invalid("technique", "(its shapes)", &format!("valid shapes: {e}"))
            }
        }
    }

    /// `[uncertainty]` of a flight problem: the flight's spreads, and the
    /// touchdown spreads the older commands read (defaults, with the shared
    /// `angular_momentum_rel` and `vx0 = vx`'s spread).
    fn flight_uncertainty(
        &self,
        t: Option<&Table>,
    ) -> Result<(super::FlightUncertainty, Uncertainty), ProblemError> {
        let d = super::FlightUncertainty::default();
        let Some(t) = t else {
            return Ok((d, touchdown_uncertainty_of(&d)));
        };
        if let Some((k, v)) = t
            .iter()
            .find(|(k, _)| TOUCHDOWN_ONLY_UNCERTAINTY_KEYS.contains(&k.as_str()))
        {
            return Err(self.invalid(
                &format!("uncertainty.{k}"),
                show(v),
                &format!(
                    "no touchdown spread with [takeoff] (the flight sets it); the flight's spreads are \
                     uncertainty.{{{}}}",
                    FLIGHT_UNCERTAINTY_KEYS.join(", ")
                ),
            ));
        }
        self.only(t, "uncertainty.", FLIGHT_UNCERTAINTY_KEYS)?;
        let s = "uncertainty";
        let sd = |key: &str, limit: &Limit, default: f64| -> Result<f64, ProblemError> {
            Ok(self
                .number(t, s, key, "a standard deviation", limit)?
                .unwrap_or(default))
        };
        let fu = super::FlightUncertainty {
            vx_m_s: sd("takeoff_vx_m_s", &limits::VELOCITY_SD_M_S, d.vx_m_s)?,
            vy_m_s: sd("takeoff_vy_m_s", &limits::VELOCITY_SD_M_S, d.vy_m_s)?,
            angular_momentum_rel: sd(
                "angular_momentum_rel",
                &limits::H_SD_REL,
                d.angular_momentum_rel,
            )?,
            trunk_angle_rad: sd(
                "takeoff_trunk_angle_rad",
                &limits::TRUNK_ANGLE_SD_RAD,
                d.trunk_angle_rad,
            )?,
            open_s: sd("open_timing_s", &limits::OPEN_TIMING_SD_S, d.open_s)?,
        };
        Ok((fu, touchdown_uncertainty_of(&fu)))
    }

    /// `[takeoff]` and `[technique]` → the flight and the dismount derived
    /// from its nominal flight (docs/model.md §11).
    fn flight(
        &self,
        takeoff: &Table,
        technique: &Table,
        body: &ProblemBody,
        gymnast: &Gymnast,
        model: &ModelSettings,
        uncertainty: super::FlightUncertainty,
    ) -> Result<(super::ProblemFlight, Dismount), ProblemError> {
        use super::LandingShape;
        use crate::flight::{Arrival, Flight, Takeoff};
        let (to, te) = ("takeoff", "technique");
        // Shapes.
        let (takeoff_shape, s_takeoff) = self.required_shape_name(takeoff, to, "shape", body)?;
        let (flight_shape, s_flight) =
            self.required_shape_name(technique, te, "flight_shape", body)?;
        let named_landing = self.shape_name(technique, te, "landing_shape", body)?;
        let landing = match (named_landing, technique.get("landing_s")) {
            (Some(_), Some(v)) => return Err(self.invalid(
                "technique.landing_s",
                show(v),
                "either technique.landing_shape (a name) or technique.landing_s (a point of the \
                     touchdown line strategy.touchdown_shapes), not both",
            )),
            (Some((name, _)), None) => LandingShape::Named(name),
            (None, _) => {
                // default_touchdown_line() made sure a line was given.
                let (s, s_range) = self
                    .number_or_range(
                        technique,
                        te,
                        "landing_s",
                        "a point s of the touchdown line strategy.touchdown_shapes (0 at its first shape, 1 at its second)",
                        &limits::LANDING_S,
                        |_| true,
                        "",
                    )?
                    .unwrap_or((0.5, Some([0.0, 1.0])));
                LandingShape::Line { s, s_range }
            }
        };
        if let LandingShape::Named(name) = &landing {
            if let Some(rule) = super::on_line::off_line_rule(body, name) {
                return Err(self.invalid(
                    "technique.landing_shape",
                    technique
                        .get("landing_shape")
                        .map_or_else(String::new, show),
                    &rule,
                ));
            }
        }
        let landing_shapes: Vec<crate::body::Shape> = match &landing {
            LandingShape::Named(n) => body
                .shapes
                .iter()
                .filter(|s| &s.name == n)
                .map(|s| s.shape)
                .collect(),
            LandingShape::Line { s, s_range } => {
                let [a, b] = s_range.unwrap_or([*s, *s]);
                vec![body.shape_at(a), body.shape_at(b)]
            }
        };
        // Durations.
        let duration = |key: &str| {
            self.required(
                technique,
                te,
                key,
                "a duration (0 is an instantaneous shape change)",
                &limits::SHAPE_CHANGE_S,
            )
        };
        let tuck_duration_s = duration("tuck_duration_s")?;
        let opening_duration_s = duration("opening_duration_s")?;
        // Take-off numbers.
        let cm_height_m = self.required(
            takeoff,
            to,
            "cm_height_m",
            "a CM height above the landing surface",
            &limits::TAKEOFF_CM_HEIGHT_M,
        )?;
        let vx_m_s = self.required(
            takeoff,
            to,
            "vx_m_s",
            "a velocity (forward positive)",
            &limits::TAKEOFF_VX_M_S,
        )?;
        let vy_m_s = self.required(
            takeoff,
            to,
            "vy_m_s",
            "a velocity (up positive)",
            &limits::TAKEOFF_VY_M_S,
        )?;
        let trunk_angle_rad = self.required(
            takeoff,
            to,
            "trunk_angle_rad",
            "a trunk angle from the vertical (positive leaning backward)",
            &limits::TRUNK_ANGLE_RAD,
        )?;
        let turns_rule = format!(
            "a whole number of full turns before the landing half-turn, 1 to {}",
            limits::SOMERSAULTS_MAX
        );
        let somersaults = match takeoff.get("somersaults") {
            Some(Value::Integer(n)) if (1..=i64::from(limits::SOMERSAULTS_MAX)).contains(n) => {
                *n as u32
            }
            Some(v @ Value::Float(_)) => {
                return Err(self.invalid(
                    "takeoff.somersaults",
                    show(v),
                    &format!("{turns_rule}, written as an integer (1, not 1.0)"),
                ))
            }
            Some(v) => return Err(self.invalid("takeoff.somersaults", show(v), &turns_rule)),
            None => return Err(self.missing("takeoff.somersaults", &turns_rule)),
        };
        // H: |H| / (the tightest shape of the flight) at most OMEGA0_MAX,
        // and at least OMEGA0_MIN at the loosest.
        let (tightest, loosest) = [s_takeoff, s_flight]
            .iter()
            .chain(landing_shapes.iter())
            .map(|s| body.body.evaluate(s).icm_kg_m2)
            .fold(
                (gymnast.inertia_min_kg_m2, gymnast.inertia_max_kg_m2),
                |(lo, hi), i| (lo.min(i), hi.max(i)),
            );
        let h_max = limits::OMEGA0_MAX_RAD_S * tightest;
        let h_min = limits::OMEGA0_MIN_RAD_S * loosest;
        let h_key = "angular_momentum_kg_m2_s";
        let h_rule = format!(
            "a non-zero H or [lo, hi] of one sign, lo <= hi, |H| in [{}, {}] kg m²/s, positive backward ({} to {} \
             rad/s over the shapes' Icm, {} to {} kg m²)",
            num(round6_up(h_min)),
            num(round6_down(h_max)),
            num(limits::OMEGA0_MIN_RAD_S),
            num(limits::OMEGA0_MAX_RAD_S),
            num(super::round6(loosest)),
            num(super::round6(tightest))
        );
        if h_min > h_max {
            return Err(self.invalid(
                "takeoff.angular_momentum_kg_m2_s",
                takeoff.get(h_key).map_or_else(|| "(missing)".to_string(), show),
                &format!(
                    "an angular momentum, but none fits these shapes: the loosest Icm, {} kg m², is more than \
                     {} times the tightest, {} kg m², so no |H| turns the body at {} to {} rad/s over them",
                    num(super::round6(loosest)),
                    num(limits::OMEGA0_MAX_RAD_S / limits::OMEGA0_MIN_RAD_S),
                    num(super::round6(tightest)),
                    num(limits::OMEGA0_MIN_RAD_S),
                    num(limits::OMEGA0_MAX_RAD_S)
                ),
            ));
        }
        let (h, h_range) = match takeoff.get(h_key) {
            None => return Err(self.missing("takeoff.angular_momentum_kg_m2_s", &h_rule)),
            Some(v @ Value::Array(a)) => {
                let p: Option<Vec<f64>> = if a.len() == 2 {
                    a.iter().map(as_f64).collect()
                } else {
                    None
                };
                match p {
                    Some(p)
                        if p.iter().all(|x| x.is_finite())
                            && same_sign_range(p[0], p[1], h_min, h_max) =>
                    {
                        (0.5 * (p[0] + p[1]), Some([p[0], p[1]]))
                    }
                    _ => {
                        return Err(self.invalid(
                            "takeoff.angular_momentum_kg_m2_s",
                            show(v),
                            &h_rule,
                        ))
                    }
                }
            }
            Some(_) => {
                let h = self
                    .angular_momentum(
                        takeoff,
                        to,
                        h_key,
                        [h_min, h_max],
                        ["Icm of the loosest shape", "Icm of the tightest shape"],
                    )?
                    .unwrap_or(f64::NAN);
                (h, None)
            }
        };
        // The opening.
        let tuck_note = format!(
            "; not before the tuck is complete (technique.tuck_duration_s = {} s)",
            num(tuck_duration_s)
        );
        let (open_s, open_range_s) = self
            .number_or_range(
                technique,
                te,
                "open_s",
                "an opening time (s after take-off)",
                &limits::OPEN_S,
                |x| x >= tuck_duration_s,
                &tuck_note,
            )?
            .ok_or_else(|| {
                self.missing(
                    "technique.open_s",
                    &format!(
                        "an opening time (s after take-off), or [lo, hi] for the planner, in {}{tuck_note}",
                        limits::OPEN_S.describe()
                    ),
                )
            })?;
        let takeoff_state = Takeoff {
            cm_height_m,
            vx_m_s,
            vy_m_s,
            angular_momentum_kg_m2_s: h,
            trunk_angle_rad,
            somersaults,
        };
        takeoff_state.validate().map_err(|e| self.flight_error(e))?;
        let pf = super::ProblemFlight {
            takeoff: takeoff_state,
            angular_momentum_range_kg_m2_s: h_range,
            takeoff_shape,
            flight_shape,
            tuck_duration_s,
            opening_duration_s,
            landing,
            open_s,
            open_range_s,
            uncertainty,
        };
        let tech = pf.technique(body, None).ok_or_else(|| {
            self.invalid("technique", "(its shapes)", "shape names of [body.shapes]")
        })?;
        tech.validate().map_err(|e| self.flight_error(e))?;
        let flight =
            Flight::new(&body.body, &tech, model.gravity_m_s2).map_err(|e| self.flight_error(e))?;
        for o in open_range_s.unwrap_or([open_s, open_s]) {
            flight.check_open_s(o).map_err(|e| self.flight_error(e))?;
        }
        // The body at take-off stands on the floor or above it: a CM lower
        // than the take-off shape allows puts the body in the floor (the
        // flight's floor contact is then never found).
        let (lowest, _) = flight.pose_at(&takeoff_state, open_s, 0.0).lowest();
        if lowest < -TAKEOFF_BELOW_FLOOR_M {
            return Err(self.invalid(
                "takeoff.cm_height_m",
                num(cm_height_m),
                &format!(
                    "a take-off with the body on or above the floor: in the take-off shape at trunk_angle_rad = {} its lowest point is {} m below the CM, so cm_height_m must be at least {} m",
                    num(trunk_angle_rad),
                    num(super::round6(cm_height_m - lowest)),
                    // Rounded up to the micrometre, so that the height
                    // shown is itself allowed.
                    num(((cm_height_m - lowest - TAKEOFF_BELOW_FLOOR_M + 1e-9) * 1e6).ceil() / 1e6)
                ),
            ));
        }
        // The dismount of the nominal flight (docs/model.md §11).
        let g = model.gravity_m_s2;
        let vy0 = match flight.fly_unchecked(&takeoff_state, open_s) {
            Arrival::Touchdown(td) => td.vy0_m_s,
            Arrival::NoLanding(_) => {
                // The CM falling to the landing shape's standing CM height
                // (ankle height + r, the CM above the ankle).
                let (_, r) = flight.landing_inertia();
                let stand = body.body.ankle_height_m() + r;
                let disc = vy_m_s * vy_m_s + 2.0 * g * (cm_height_m - stand);
                if disc <= 0.0 {
                    return Err(self.invalid(
                        "takeoff.vy_m_s",
                        num(vy_m_s),
                        &format!(
                            "a take-off whose CM rises to the landing shape's standing CM height {} m \
                             (from takeoff.cm_height_m = {} m it peaks at {} m): the flight cannot come \
                             down onto the feet",
                            num(super::round6(stand)),
                            num(cm_height_m),
                            num(super::round6(cm_height_m + vy_m_s.max(0.0).powi(2) / (2.0 * g)))
                        ),
                    ));
                }
                -disc.sqrt()
            }
        };
        if !limits::VY0_M_S.contains(vy0) {
            return Err(self.invalid(
                "takeoff.vy_m_s",
                num(vy_m_s),
                &format!(
                    "a take-off whose nominal touchdown velocity vy0 = vy - g t lies in {} (here {})",
                    limits::VY0_M_S.describe(),
                    num(super::round6(vy0))
                ),
            ));
        }
        let dismount = Dismount {
            angular_momentum_kg_m2_s: h,
            angular_momentum_range_kg_m2_s: h_range,
            vx0_m_s: vx_m_s,
            vy0_m_s: vy0,
            release: None,
        };
        Ok((pf, dismount))
    }
}

/// How far below the floor the take-off pose's lowest point may lie (m): a
/// gymnast pushing off from her toes, drawn as a rigid stick figure leaning
/// with her trunk, can dip a few centimetres below it; the examples' lowest
/// points are 4 mm to 2.2 m above.
const TAKEOFF_BELOW_FLOOR_M: f64 = 0.05;

/// The touchdown spreads of a flight problem (for the commands that read
/// [`Uncertainty`]): the defaults, with the shared `angular_momentum_rel`
/// and `vx0`'s spread that of the take-off `vx` (`vx0 = vx`).
fn touchdown_uncertainty_of(f: &super::FlightUncertainty) -> Uncertainty {
    Uncertainty {
        angular_momentum_rel: f.angular_momentum_rel,
        vx0_m_s: f.vx_m_s,
        ..Uncertainty::default()
    }
}
