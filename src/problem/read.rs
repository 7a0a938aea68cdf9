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

use super::limits;
use super::Limit;
use super::{
    Dismount, Gymnast, ModelSettings, Problem, ProblemBody, ProblemError, Strategy, Uncertainty,
};
use crate::balance::BalanceRule;
use crate::fmt::num;

/// Longest echo of the input in a message (characters): a value, a key or
/// the parser's own text is cut there with "…".
const ECHO_MAX_CHARS: usize = 80;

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

/// `s` with every control character escaped (`\u{0}`), cut to
/// [`ECHO_MAX_CHARS`] characters.
pub(super) fn show_str(s: &str) -> String {
    cut(s, ECHO_MAX_CHARS)
}

/// `s` with every control character escaped, cut to `max` characters
/// with "…".
fn cut(s: &str, max: usize) -> String {
    let mut out = String::new();
    for (k, c) in s.chars().enumerate() {
        if k == max {
            out.push('…');
            break;
        }
        if c.is_control() {
            out.push_str(&format!("\\u{{{:x}}}", c as u32));
        } else {
            out.push(c);
        }
    }
    out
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

/// ` (line L, column C)` of the error's start, counted in characters.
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
    format!(" (line {line}, column {column})")
}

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
];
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
        let d = self.required_section(top, "dismount")?;
        let model = match self.section(top, "model")? {
            Some(m) => self.model(m)?,
            None => ModelSettings::default(),
        };
        let strategy_table = self.section(top, "strategy")?;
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
                let (g, body) = self.body(b, strategy_table)?;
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
        let dismount = self.dismount(d, &gymnast, model.gravity_m_s2)?;
        self.impact_turn(&model, &gymnast, &dismount)?;
        let uncertainty = match self.section(top, "uncertainty")? {
            Some(u) => self.uncertainty(u, &gymnast)?,
            None => Uncertainty::default(),
        };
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
            flight: None,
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
        let curve = self.radius_curve(t, imin, imax, toe_m, heel_m)?;
        Ok(Gymnast {
            height_m,
            mass_kg,
            toe_m,
            heel_m,
            inertia_min_kg_m2: imin,
            inertia_max_kg_m2: imax,
            radius_curve: curve,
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
        // ω0 = H / Icm is largest at inertia_min.
        let imin = g.inertia_min_kg_m2;
        let h_limit = Limit::open_below(0.0, limits::OMEGA0_MAX_RAD_S * imin, "kg m²/s");
        let h_what = format!(
            "a positive (backward) angular momentum with H / inertia_min_kg_m2 at most {} rad/s, that is",
            num(limits::OMEGA0_MAX_RAD_S)
        );
        let h = self.number(t, s, "angular_momentum_kg_m2_s", &h_what, &h_limit)?;
        let range_key = "dismount.angular_momentum_range_kg_m2_s";
        let range = self.pair(
            t,
            range_key,
            "angular_momentum_range_kg_m2_s",
            |lo, hi| lo > 0.0 && lo <= hi && h_limit.contains(hi),
            &format!(
                "[lo, hi] in kg m²/s with 0 < lo <= hi <= {} (H / inertia_min_kg_m2 at most {} rad/s)",
                num(h_limit.hi),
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

    /// The body's turn during impact at the fastest touchdown rotation,
    /// `(H_max / inertia_min) · impact_duration_s / 2`, at most
    /// [`limits::IMPACT_TURN_MAX_RAD`].
    fn impact_turn(
        &self,
        model: &ModelSettings,
        g: &Gymnast,
        d: &Dismount,
    ) -> Result<(), ProblemError> {
        let h_max = d
            .angular_momentum_range_kg_m2_s
            .map_or(d.angular_momentum_kg_m2_s, |[_, hi]| hi);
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
                short(2.0 * limits::IMPACT_TURN_MAX_RAD / omega_max),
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
    ) -> Result<(Gymnast, ProblemBody), ProblemError> {
        use super::body::{BodyModel, NamedShape, TABLE_POINTS};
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
                let base = std::path::Path::new(self.file)
                    .parent()
                    .unwrap_or(std::path::Path::new(""));
                let path = base.join(given);
                let shown = show(&t["measurements"]);
                let text = super::read_text(&path).map_err(|e| {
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
        let key = "strategy.touchdown_shapes";
        let v = strategy
            .and_then(|st| st.get("touchdown_shapes"))
            .ok_or_else(|| self.missing(key, &rule))?;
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
        let [a, b] = match pick.as_deref() {
            Some([a, b]) if a.name != b.name => [(*a).clone(), (*b).clone()],
            _ => return Err(self.invalid(key, show(v), &rule)),
        };
        let mut problem_body = ProblemBody {
            model,
            mass_kg: body.mass_kg(),
            height_m,
            shapes,
            touchdown_names: [a.name.clone(), b.name.clone()],
            touchdown: [a.shape, b.shape],
            body,
            s_nodes: Vec::new(),
        };
        // The dense table, checked strictly monotone in Icm.
        let n = TABLE_POINTS;
        let mut nodes: Vec<(f64, [f64; 2])> = (0..n)
            .map(|k| {
                let s = k as f64 / (n - 1) as f64;
                let e = problem_body.evaluate_at(s);
                (s, [e.icm_kg_m2, e.r_m])
            })
            .collect();
        let increasing = nodes[n - 1].1[0] > nodes[0].1[0];
        if !increasing {
            nodes.reverse();
        }
        if let Some(w) = nodes.windows(2).find(|w| w[1].1[0] <= w[0].1[0]) {
            return Err(self.invalid(
                key,
                show(v),
                &format!(
                    "two shapes between which Icm changes strictly monotonically; from `{}` to `{}` it does not (Icm = {} kg m² at s = {} and {} kg m² at s = {}): choose shapes so that Icm only grows (or only shrinks) along the line",
                    a.name,
                    b.name,
                    num(super::round6(w[0].1[0])),
                    num(super::round6(w[0].0)),
                    num(super::round6(w[1].1[0])),
                    num(super::round6(w[1].0)),
                ),
            ));
        }
        let max_foot = toe_m.max(heel_m);
        if let Some((s_bad, [icm, r])) = nodes.iter().find(|(_, p)| p[1] <= max_foot) {
            return Err(self.invalid(
                key,
                show(v),
                &format!(
                    "shapes whose ankle-to-CM distance r exceeds toe_m and heel_m (max {}) along the line; r = {} m at s = {} (Icm {})",
                    num(max_foot),
                    num(super::round6(*r)),
                    num(super::round6(*s_bad)),
                    num(super::round6(*icm))
                ),
            ));
        }
        problem_body.s_nodes = nodes.iter().map(|(s, _)| *s).collect();
        let radius_curve: Vec<[f64; 2]> = nodes.iter().map(|(_, p)| *p).collect();
        let gymnast = Gymnast {
            height_m,
            mass_kg: problem_body.mass_kg,
            toe_m,
            heel_m,
            inertia_min_kg_m2: radius_curve[0][0],
            inertia_max_kg_m2: radius_curve[n - 1][0],
            radius_curve,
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
